// Unit tests of the perception pieces that need no rendering: lexicon, encoders, recognition,
// query parsing, description formatting.
#include <gtest/gtest.h>

#include "kecra/perception/description.hpp"
#include "kecra/perception/encoders.hpp"
#include "kecra/perception/lexicon.hpp"
#include "kecra/perception/recognition.hpp"

namespace kecra::perception {
namespace {

TEST(PerceptionLexicon, LoadsDefaultWordsAndFindsAliases) {
  const Lexicon lexicon = Lexicon::LoadDefault();
  ASSERT_TRUE(lexicon.FindColour("purple"));
  EXPECT_EQ(lexicon.FindColour("violet"), lexicon.FindColour("purple"));
  ASSERT_TRUE(lexicon.FindNoun("beer can"));
  EXPECT_EQ(lexicon.FindNoun("beer"), lexicon.FindNoun("beer can"));
  EXPECT_FALSE(lexicon.FindNoun("giraffe"));
  EXPECT_GE(lexicon.max_noun_words(), 2);
}

TEST(PerceptionLexicon, SrgbToLabMatchesReferenceValues) {
  const Lab white = SrgbToLab(1.0, 1.0, 1.0);
  EXPECT_NEAR(white[0], 100.0, 0.05);
  EXPECT_NEAR(white[1], 0.0, 0.05);
  EXPECT_NEAR(white[2], 0.0, 0.05);
  const Lab red = SrgbToLab(static_cast<unsigned char>(255), 0, 0);
  EXPECT_NEAR(red[0], 53.24, 0.1);
  EXPECT_NEAR(red[1], 80.09, 0.1);
  EXPECT_NEAR(red[2], 67.20, 0.1);
}

TEST(PerceptionQueries, ParsesCommaListNormalisedWithoutDuplicates) {
  EXPECT_EQ(ParseQueryList("Red Cube,  purple   cube; beer can,red cube,,"),
            (std::vector<std::string>{"red cube", "purple cube", "beer can"}));
  EXPECT_TRUE(ParseQueryList(" , ;").empty());
}

TEST(PerceptionEncoders, TextEncoderRejectsUnknownWordsAndAcceptsKnownOnes) {
  HandBuiltTextEncoder text(Lexicon::LoadDefault());
  std::string why;
  EXPECT_FALSE(text.Encode("flying spaghetti", &why));
  EXPECT_NE(why.find("no known"), std::string::npos) << why;
  EXPECT_FALSE(text.Encode("", &why));
  const auto v = text.Encode("shiny red cube", &why);
  ASSERT_TRUE(v);
  EXPECT_NE(why.find("shiny"), std::string::npos) << why;
  EXPECT_EQ(static_cast<int>(v->size()), text.dimension());
  EXPECT_NEAR(CosineSimilarity(*v, *v), 1.0, 1e-12);
}

TEST(PerceptionEncoders, ImageFeaturesOfACubeMatchItsNameAndNotOthers) {
  const Lexicon lexicon = Lexicon::LoadDefault();
  HandBuiltTextEncoder text(lexicon);
  HandBuiltImageEncoder image(lexicon);
  CandidateMeasurement red_cube;
  red_cube.size = Vec3(0.051, 0.049, 0.05);
  red_cube.roundness = 0.97;
  red_cube.colour = SrgbToLab(0.9, 0.05, 0.05);
  const FeatureVector v = image.Encode(render::Frame{}, Candidate{}, red_cube);
  std::string why;
  const double same = CosineSimilarity(*text.Encode("red cube", &why), v);
  const double wrong_colour = CosineSimilarity(*text.Encode("yellow cube", &why), v);
  const double wrong_shape = CosineSimilarity(*text.Encode("red beer can", &why), v);
  EXPECT_GT(same, 0.9);
  EXPECT_LT(wrong_colour, 0.5);
  EXPECT_LT(wrong_shape, 0.5);
}

TEST(PerceptionRecognition, SoftmaxScoreAndFloorDecideMatches) {
  const Lexicon lexicon = Lexicon::LoadDefault();
  HandBuiltTextEncoder text(lexicon);
  HandBuiltImageEncoder image(lexicon);
  CandidateMeasurement red, blue;
  red.size = blue.size = Vec3(0.05, 0.05, 0.05);
  red.colour = SrgbToLab(0.9, 0.05, 0.05);
  blue.colour = SrgbToLab(0.05, 0.1, 0.9);
  const std::vector<FeatureVector> features = {image.Encode({}, {}, red), image.Encode({}, {}, blue)};
  const auto matches = Recognise({"blue cube", "red cube", "yellow cube", "unicorn"}, features, text);
  ASSERT_EQ(matches.size(), 4u);
  EXPECT_EQ(matches[0].candidate, 1);
  EXPECT_EQ(matches[1].candidate, 0);
  EXPECT_GT(matches[0].score, 0.2);
  EXPECT_EQ(matches[2].candidate, -1);
  EXPECT_TRUE(matches[2].understood);
  EXPECT_FALSE(matches[2].message.empty());
  EXPECT_EQ(matches[3].candidate, -1);
  EXPECT_FALSE(matches[3].understood);
  // No candidates at all: nothing matches, nothing crashes.
  const auto none = Recognise({"red cube"}, {}, text);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].candidate, -1);
}

}  // namespace
}  // namespace kecra::perception
