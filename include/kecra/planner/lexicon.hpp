// The reference planner's vocabulary, read from assets/planner/lexicon.yaml: verbs, spatial
// phrases with their readings, colours, nouns, anaphora, sequencing words, arm phrases and the
// words that feedback sentences are read with. The C++ code knows only these categories.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace kecra::planner {

using Phrase = std::vector<std::string>;  // lower-case words

// One group of spatial phrases, e.g. "beside" with readings left_of and right_of.
struct RelationGroup {
  std::string group;                  // the name used by preferences ("beside", "next to")
  std::vector<std::string> readings;  // relation names of the task format; >1 = ambiguous
  std::vector<Phrase> phrases;
};

struct Lexicon {
  std::vector<std::pair<Phrase, Phrase>> synonyms;  // replaced before parsing, longest first
  std::vector<std::string> colours;
  std::map<std::string, std::vector<Phrase>> nouns;  // noun class -> words
  std::vector<Phrase> anaphora;
  std::map<std::string, std::vector<Phrase>> verbs;  // move, stack, pick, handover, release, ready
  std::vector<RelationGroup> relations;
  std::vector<Phrase> sequencing;
  std::vector<Phrase> before;
  std::vector<Phrase> after;
  std::vector<std::string> verb_suffixes;  // "ing", "ed", ...: "stacking" reads as "stack"
  std::vector<std::string> clause_breaks;
  std::map<std::string, std::vector<Phrase>> arms;  // left, right, other
  std::vector<Phrase> preference_markers;
  std::map<std::string, std::vector<Phrase>> direction_words;  // relation -> words
  std::vector<Phrase> reach_complaints;
  std::vector<Phrase> handover_requests;
  std::vector<Phrase> negations;
  std::vector<Phrase> arm_requests;
  std::vector<Phrase> distance_words;
  std::vector<Phrase> drop_words;
  std::map<std::string, double> units;  // unit word -> metres
  // Offset directions: name -> (unit shift (dx, dy) in the frame axes, the phrases that say it).
  std::map<std::string, std::pair<std::pair<double, double>, std::vector<Phrase>>> offsets;
  std::vector<Phrase> overshoot_words;
  std::vector<Phrase> shortfall_words;
  std::vector<Phrase> state_markers;       // a clause that says how things are now ("it's", "you put")
  std::vector<Phrase> desire_markers;      // a clause that says how they should be ("should", "I want")
  std::vector<Phrase> flip_phrases;        // "the other side", "flip it": the opposite of the plan's relation
  std::vector<Phrase> wrong_object_cues;   // "wrong cube", "I meant", "not that one"
  std::vector<Phrase> wrong_doings;        // "you moved", "you grabbed": the object after it was the wrong one
  std::vector<Phrase> post_negations;      // "the left side is off limits": a refusal after the relation
  std::vector<Phrase> missing_step_cues;   // "still", "you forgot", "what about"
  std::vector<Phrase> distance_cues;       // "apart", "between", "centre to centre"
  std::vector<Phrase> arm_references;      // "that arm", "the arm you picked": the plan's arm
  std::vector<Phrase> arm_complaints;      // a reach complaint only when an arm is named ("too far from")
  std::vector<Phrase> imperative_leads;    // words before an imperative verb ("please", "just")
  std::vector<Phrase> modals;              // "can", "could": a modal, not the can noun, before...
  std::vector<Phrase> modal_followers;     // ...one of these ("you", "the", "it")
  std::vector<Phrase> instruction_negations;  // a clause of an instruction that asks for nothing ("don't", "without")

  // The relation group a name refers to ("beside"), or nullptr.
  const RelationGroup* FindGroup(std::string_view name) const;
};

// Loads a lexicon file; throws InputError naming the file and the offending key or value.
Lexicon LoadLexicon(const std::filesystem::path& path);

// The default lexicon file: assets/planner/lexicon.yaml under kecra::DataDir().
std::filesystem::path DefaultLexiconPath();

// Lower-cases `text` and splits it into words and punctuation tokens (",", ".", "'s", ...);
// hyphens and slashes separate words, apostrophes inside words are kept ("can't").
std::vector<std::string> Tokenize(std::string_view text);

// Tokenize, then apply the lexicon's synonyms.
std::vector<std::string> Normalize(const Lexicon& lexicon, std::string_view text);

// Length of the longest phrase of `phrases` that starts at tokens[i] (0 if none).
std::size_t MatchAt(const std::vector<std::string>& tokens, std::size_t i, const std::vector<Phrase>& phrases);

// True if any phrase of `phrases` occurs anywhere in `tokens`.
bool Contains(const std::vector<std::string>& tokens, const std::vector<Phrase>& phrases);

}  // namespace kecra::planner
