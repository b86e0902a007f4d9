#include "kecra/planner/lexicon.hpp"

#include <algorithm>
#include <cctype>

#include <yaml-cpp/yaml.h>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"

namespace kecra::planner {
namespace {

// Splits a phrase of the lexicon into tokens the way instructions are split.
Phrase ToPhrase(const std::string& text) { return Tokenize(text); }

struct Reader {
  std::string file;

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError("lexicon " + file + ": key '" + key + "': " + what);
  }

  const YAML::Node Need(const YAML::Node& node, const std::string& key) const {
    const YAML::Node child = node[key];
    if (!child) Fail(key, "is missing");
    return child;
  }

  std::vector<Phrase> Phrases(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) Fail(key, "must be a list of phrases");
    std::vector<Phrase> out;
    for (const auto& item : node) {
      if (!item.IsScalar()) Fail(key, "must be a list of phrases, found a non-text item");
      Phrase phrase = ToPhrase(item.as<std::string>());
      if (phrase.empty()) Fail(key, "has an empty phrase '" + item.as<std::string>() + "'");
      out.push_back(std::move(phrase));
    }
    return out;
  }

  std::map<std::string, std::vector<Phrase>> PhraseMap(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) Fail(key, "must be a map of name -> list of phrases");
    std::map<std::string, std::vector<Phrase>> out;
    for (const auto& item : node) {
      const std::string name = item.first.as<std::string>();
      out[name] = Phrases(item.second, key + "." + name);
    }
    return out;
  }
};

}  // namespace

const RelationGroup* Lexicon::FindGroup(std::string_view name) const {
  for (const RelationGroup& g : relations) {
    if (g.group == name) return &g;
  }
  return nullptr;
}

std::vector<std::string> Tokenize(std::string_view input) {
  // Typographic apostrophes (U+2019) read as ASCII ones.
  std::string text(input);
  for (std::size_t at = text.find("\xE2\x80\x99"); at != std::string::npos; at = text.find("\xE2\x80\x99", at)) {
    text.replace(at, 3, "'");
  }
  for (const char* dash : {"\xE2\x80\x93", "\xE2\x80\x94"}) {  // en and em dashes read as " - "
    for (std::size_t at = text.find(dash); at != std::string::npos; at = text.find(dash, at)) text.replace(at, 3, " - ");
  }
  std::vector<std::string> tokens;
  std::string word;
  const auto flush = [&] {
    if (!word.empty()) tokens.push_back(word);
    word.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (std::isalnum(c) || c >= 0x80 || (c == '.' && !word.empty() && std::isdigit(static_cast<unsigned char>(word.back())) &&
                                         i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
      word.push_back(static_cast<char>(std::tolower(c)));
    } else if (c == '\'') {
      // "can't" stays one word, "cube's" becomes "cube" "'s".
      if (!word.empty() && i + 1 < text.size() && std::tolower(static_cast<unsigned char>(text[i + 1])) == 's' &&
          (i + 2 >= text.size() || !std::isalnum(static_cast<unsigned char>(text[i + 2])))) {
        flush();
        tokens.push_back("'s");
        ++i;
      } else if (!word.empty() && i + 1 < text.size() && std::isalpha(static_cast<unsigned char>(text[i + 1]))) {
        word.push_back('\'');  // "can't", "you've"; a closing quote ("'next to'") ends the word
      } else {
        flush();
      }
    } else if (c == ',' || c == '.' || c == ';' || c == ':' || c == '!' || c == '?') {
      flush();
      tokens.push_back(std::string(1, static_cast<char>(c)));
    } else if (c == '-' && word.empty() && (i + 1 >= text.size() || text[i + 1] == ' ')) {
      flush();  // a dash between words ("Wrong cube - I wanted ...") separates clauses like a comma
      tokens.push_back(",");
    } else if (c == '=') {
      flush();
      tokens.push_back("means");
    } else {
      flush();
    }
  }
  flush();
  return tokens;
}

std::vector<std::string> Normalize(const Lexicon& lexicon, std::string_view text) {
  const std::vector<std::string> raw = Tokenize(text);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < raw.size();) {
    bool replaced = false;
    for (const auto& [from, to] : lexicon.synonyms) {  // longest first
      if (i + from.size() <= raw.size() && std::equal(from.begin(), from.end(), raw.begin() + static_cast<long>(i))) {
        out.insert(out.end(), to.begin(), to.end());
        i += from.size();
        replaced = true;
        break;
      }
    }
    if (!replaced) out.push_back(raw[i++]);
  }
  return out;
}

std::size_t MatchAt(const std::vector<std::string>& tokens, std::size_t i, const std::vector<Phrase>& phrases) {
  std::size_t best = 0;
  for (const Phrase& p : phrases) {
    if (p.size() > best && i + p.size() <= tokens.size() &&
        std::equal(p.begin(), p.end(), tokens.begin() + static_cast<long>(i))) {
      best = p.size();
    }
  }
  return best;
}

bool Contains(const std::vector<std::string>& tokens, const std::vector<Phrase>& phrases) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (MatchAt(tokens, i, phrases) > 0) return true;
  }
  return false;
}

Lexicon LoadLexicon(const std::filesystem::path& path) {
  Reader r{path.string()};
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw InputError("lexicon " + path.string() + ": cannot be read: " + e.what());
  }
  if (!root.IsMap()) r.Fail("(top level)", "must be a map");
  if (r.Need(root, "version").as<int>() != 1) r.Fail("version", "must be 1, got " + root["version"].as<std::string>());
  Lexicon lex;
  try {
    for (const auto& item : r.Need(root, "synonyms")) {
      lex.synonyms.emplace_back(ToPhrase(item.first.as<std::string>()), ToPhrase(item.second.as<std::string>()));
    }
    std::stable_sort(lex.synonyms.begin(), lex.synonyms.end(),
                     [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
    for (const auto& c : r.Need(root, "colours")) lex.colours.push_back(c.as<std::string>());
    lex.nouns = r.PhraseMap(r.Need(root, "nouns"), "nouns");
    lex.anaphora = r.Phrases(r.Need(root, "anaphora"), "anaphora");
    lex.verbs = r.PhraseMap(r.Need(root, "verbs"), "verbs");
    for (const char* v : {"move", "stack", "pick", "handover", "release", "ready"}) {
      if (!lex.verbs.count(v)) r.Fail(std::string("verbs.") + v, "is missing");
    }
    static const std::vector<std::string> kKnown = {"on_top", "left_of", "right_of", "in_front_of", "behind", "at"};
    for (const auto& g : r.Need(root, "relations")) {
      RelationGroup group;
      group.group = r.Need(g, "group").as<std::string>();
      for (const auto& reading : r.Need(g, "readings")) {
        const std::string name = reading.as<std::string>();
        if (std::find(kKnown.begin(), kKnown.end(), name) == kKnown.end()) {
          r.Fail("relations." + group.group + ".readings", "unknown relation '" + name + "'");
        }
        group.readings.push_back(name);
      }
      if (group.readings.empty()) r.Fail("relations." + group.group + ".readings", "is empty");
      group.phrases = r.Phrases(r.Need(g, "phrases"), "relations." + group.group + ".phrases");
      lex.relations.push_back(std::move(group));
    }
    lex.sequencing = r.Phrases(r.Need(root, "sequencing"), "sequencing");
    lex.before = r.Phrases(r.Need(root, "before"), "before");
    lex.after = r.Phrases(r.Need(root, "after"), "after");
    for (const auto& v : r.Need(root, "verb_suffixes")) lex.verb_suffixes.push_back(v.as<std::string>());
    for (const auto& b : r.Need(root, "clause_breaks")) lex.clause_breaks.push_back(b.as<std::string>());
    lex.arms = r.PhraseMap(r.Need(root, "arms"), "arms");
    const YAML::Node fb = r.Need(root, "feedback");
    lex.preference_markers = r.Phrases(r.Need(fb, "preference_markers"), "feedback.preference_markers");
    lex.direction_words = r.PhraseMap(r.Need(fb, "direction_words"), "feedback.direction_words");
    lex.reach_complaints = r.Phrases(r.Need(fb, "reach_complaints"), "feedback.reach_complaints");
    lex.handover_requests = r.Phrases(r.Need(fb, "handover_requests"), "feedback.handover_requests");
    lex.negations = r.Phrases(r.Need(fb, "negations"), "feedback.negations");
    lex.arm_requests = r.Phrases(r.Need(fb, "arm_requests"), "feedback.arm_requests");
    lex.distance_words = r.Phrases(r.Need(fb, "distance_words"), "feedback.distance_words");
    lex.drop_words = r.Phrases(r.Need(fb, "drop_words"), "feedback.drop_words");
    for (const auto& u : r.Need(fb, "units")) lex.units[u.first.as<std::string>()] = u.second.as<double>();
    for (const auto& d : r.Need(fb, "offsets")) {
      const std::string name = d.first.as<std::string>();
      const YAML::Node shift = r.Need(d.second, "shift");
      if (!shift.IsSequence() || shift.size() != 2) r.Fail("feedback.offsets." + name + ".shift", "must be [dx, dy]");
      lex.offsets[name] = {{shift[0].as<double>(), shift[1].as<double>()},
                           r.Phrases(r.Need(d.second, "phrases"), "feedback.offsets." + name + ".phrases")};
    }
    lex.overshoot_words = r.Phrases(r.Need(fb, "overshoot_words"), "feedback.overshoot_words");
    lex.shortfall_words = r.Phrases(r.Need(fb, "shortfall_words"), "feedback.shortfall_words");
    lex.state_markers = r.Phrases(r.Need(fb, "state_markers"), "feedback.state_markers");
    lex.desire_markers = r.Phrases(r.Need(fb, "desire_markers"), "feedback.desire_markers");
    lex.flip_phrases = r.Phrases(r.Need(fb, "flip_phrases"), "feedback.flip_phrases");
    lex.wrong_object_cues = r.Phrases(r.Need(fb, "wrong_object_cues"), "feedback.wrong_object_cues");
    lex.wrong_doings = r.Phrases(r.Need(fb, "wrong_doings"), "feedback.wrong_doings");
    lex.post_negations = r.Phrases(r.Need(fb, "post_negations"), "feedback.post_negations");
    lex.missing_step_cues = r.Phrases(r.Need(fb, "missing_step_cues"), "feedback.missing_step_cues");
    lex.distance_cues = r.Phrases(r.Need(fb, "distance_cues"), "feedback.distance_cues");
    lex.arm_references = r.Phrases(r.Need(fb, "arm_references"), "feedback.arm_references");
    lex.arm_complaints = r.Phrases(r.Need(fb, "arm_complaints"), "feedback.arm_complaints");
    lex.imperative_leads = r.Phrases(r.Need(fb, "imperative_leads"), "feedback.imperative_leads");
    lex.modals = r.Phrases(r.Need(root, "modals"), "modals");
    lex.modal_followers = r.Phrases(r.Need(root, "modal_followers"), "modal_followers");
    lex.instruction_negations = r.Phrases(r.Need(root, "instruction_negations"), "instruction_negations");
  } catch (const YAML::Exception& e) {
    throw InputError("lexicon " + path.string() + ": " + e.what());
  }
  return lex;
}

std::filesystem::path DefaultLexiconPath() { return AssetPath("planner/lexicon.yaml"); }

}  // namespace kecra::planner
