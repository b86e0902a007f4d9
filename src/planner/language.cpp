#include "kecra/planner/language.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <set>

namespace kecra::planner {
namespace {

// One recognised piece of a clause.
struct Item {
  enum Type { kMention, kAnaphora, kRelation, kVerb, kArm, kPossessiveDirection } type;
  std::size_t pos = 0;
  std::size_t len = 0;
  std::string value;  // mention: object name; relation: group; verb: verb kind; arm: left/right/other
  bool resolved = true;  // mention: matched an environment object
  bool arm_is_target = false;  // arm phrase preceded by "to": the receiving arm
};

// The noun class of an environment name ("beer can" -> "can"), or its last word.
std::string NounClass(const Lexicon& lex, const std::string& name) {
  const auto tokens = Normalize(lex, name);
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    for (const auto& [cls, words] : lex.nouns) {
      if (MatchAt(tokens, i, words) > 0 && tokens[i] != "one") return cls;
    }
  }
  return tokens.empty() ? "" : tokens.back();
}

std::string ColourOf(const Lexicon& lex, const std::string& name) {
  for (const auto& t : Normalize(lex, name)) {
    if (std::find(lex.colours.begin(), lex.colours.end(), t) != lex.colours.end()) return t;
  }
  return "";
}

// Replaces an inflected word that is not in the lexicon by its verb stem.
void StemVerbs(const Lexicon& lex, std::vector<std::string>& tokens) {
  std::set<std::string> known, verb_heads;
  const auto add = [&](const std::vector<Phrase>& ps) {
    for (const auto& p : ps) known.insert(p.begin(), p.end());
  };
  for (const auto& [k, ps] : lex.verbs) {
    add(ps);
    for (const auto& p : ps) verb_heads.insert(p.front());
  }
  for (const auto& g : lex.relations) add(g.phrases);
  for (const auto& [k, ps] : lex.nouns) add(ps);
  add(lex.anaphora);
  add(lex.sequencing);
  add(lex.drop_words);
  add(lex.reach_complaints);
  add(lex.preference_markers);
  for (auto& t : tokens) {
    if (known.count(t)) continue;
    for (const auto& suffix : lex.verb_suffixes) {
      if (t.size() <= suffix.size() + 1 || t.compare(t.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
      const std::string stem = t.substr(0, t.size() - suffix.size());
      for (const std::string& candidate : {stem, stem + "e", stem.substr(0, stem.size() - 1)}) {
        if (verb_heads.count(candidate)) {
          t = candidate;
          break;
        }
      }
      if (verb_heads.count(t)) break;
    }
  }
}

struct Resolver {
  const Lexicon& lex;
  const std::vector<EnvObject>& objects;

  // The object a colour and/or noun class names; `resolved` false if no object matches.
  std::string Resolve(const std::string& colour, const std::string& cls, bool& resolved) const {
    std::vector<const EnvObject*> hits;
    for (const EnvObject& o : objects) {
      if (!colour.empty() && ColourOf(lex, o.name) != colour) continue;
      if (!cls.empty() && NounClass(lex, o.name) != cls) continue;
      hits.push_back(&o);
    }
    if (hits.size() > 1) {  // prefer objects that perception found
      std::vector<const EnvObject*> found;
      for (const auto* h : hits) {
        if (h->found) found.push_back(h);
      }
      if (!found.empty()) hits = found;
    }
    if (!hits.empty() && (!colour.empty() || hits.size() == 1)) {
      resolved = hits.front()->found;
      return hits.front()->name;
    }
    resolved = false;
    return (colour.empty() ? std::string() : colour + " ") + (cls.empty() ? "cube" : cls);
  }
};

// Recognises the items of a clause, longest match first at each position.
std::vector<Item> Scan(const Lexicon& lex, const Resolver& res, const std::vector<std::string>& t) {
  std::vector<Item> items;
  for (std::size_t i = 0; i < t.size();) {
    std::size_t best = 0;
    Item item{Item::kMention, i, 0, "", true, false};
    const auto offer = [&](Item::Type type, std::size_t len, const std::string& value) {
      if (len > best) {
        best = len;
        item.type = type;
        item.value = value;
      }
    };
    for (const auto& [arm, ps] : lex.arms) offer(Item::kArm, MatchAt(t, i, ps), arm);
    for (const auto& g : lex.relations) offer(Item::kRelation, MatchAt(t, i, g.phrases), g.group);
    for (const auto& [kind, ps] : lex.verbs) offer(Item::kVerb, MatchAt(t, i, ps), kind);
    offer(Item::kAnaphora, MatchAt(t, i, lex.anaphora), "");
    // Mentions: colour [noun] or noun.
    const bool is_colour = std::find(lex.colours.begin(), lex.colours.end(), t[i]) != lex.colours.end();
    std::string cls;
    std::size_t noun_len = 0;
    const std::size_t noun_at = is_colour ? i + 1 : i;
    for (const auto& [c, ps] : lex.nouns) {
      const std::size_t n = noun_at < t.size() ? MatchAt(t, noun_at, ps) : 0;
      if (n > noun_len) {
        noun_len = n;
        cls = c;
      }
    }
    if (!is_colour && cls == "cube" && t[i] == "one") noun_len = 0;  // "one" alone is no mention
    // A modal "can" ("can the purple one be placed ...", "can you ...") is no can.
    if (!is_colour && cls == "can" && MatchAt(t, i, lex.modals) > 0 &&
        (i == 0 || t[i - 1] == "," || t[i - 1] == ":" || (i + 1 < t.size() && MatchAt(t, i + 1, lex.modal_followers) > 0))) {
      noun_len = 0;
    }
    if (is_colour || noun_len > 0) {
      const std::size_t len = (is_colour ? 1 : 0) + noun_len;
      if (len >= best) {
        bool resolved = true;
        const std::string name = res.Resolve(is_colour ? t[i] : "", cls, resolved);
        best = len;
        item.type = Item::kMention;
        item.value = name;
        item.resolved = resolved;
      }
    }
    if (best == 0) {
      ++i;
      continue;
    }
    // A relation phrase overlapped by a longer one starting inside it yields to that one
    // ("ends up on the left side of": "on the left side of", not "up on").
    bool yields = false;
    for (std::size_t j = i + 1; item.type == Item::kRelation && j < i + best; ++j) {
      for (const auto& g : lex.relations) yields = yields || MatchAt(t, j, g.phrases) > best;
    }
    if (yields) {
      ++i;
      continue;
    }
    item.len = best;
    if (item.type == Item::kArm && i > 0 && (t[i - 1] == "to" || (i > 1 && t[i - 2] == "to"))) item.arm_is_target = true;
    items.push_back(item);
    // "the blue cube's left (side)": a possessive direction.
    if (item.type == Item::kMention && i + best + 1 < t.size() && t[i + best] == "'s") {
      std::size_t dbest = 0;
      std::string rel;
      for (const auto& [r, ps] : lex.direction_words) {
        const std::size_t n = MatchAt(t, i + best + 1, ps);
        if (n > dbest) {
          dbest = n;
          rel = r;
        }
      }
      if (dbest > 0) {
        items.push_back(Item{Item::kPossessiveDirection, i + best + 1, dbest, rel, true, false});
        i += best + 1 + dbest;
        continue;
      }
    }
    i += best;
  }
  // An anaphora right after a mention is a relative pronoun ("the red cube that is ..."), and one
  // right before a mention is a determiner ("this red cube").
  std::vector<Item> out;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (items[k].type == Item::kAnaphora) {
      const bool after_mention = k > 0 && items[k - 1].type == Item::kMention &&
                                 items[k - 1].pos + items[k - 1].len + 1 >= items[k].pos;
      const bool before_mention = k + 1 < items.size() && items[k + 1].type == Item::kMention &&
                                  items[k].pos + items[k].len == items[k + 1].pos;
      if (after_mention || before_mention) continue;
    }
    out.push_back(items[k]);
  }
  return out;
}

bool HasRelationWithTarget(const std::vector<Item>& items) {
  for (std::size_t k = 0; k + 1 < items.size(); ++k) {
    if (items[k].type == Item::kRelation &&
        (items[k + 1].type == Item::kMention || items[k + 1].type == Item::kAnaphora)) {
      return true;
    }
  }
  return std::any_of(items.begin(), items.end(), [](const Item& it) { return it.type == Item::kPossessiveDirection; });
}

bool HasVerb(const std::vector<Item>& items) {
  return std::any_of(items.begin(), items.end(), [](const Item& it) { return it.type == Item::kVerb; });
}

// "the cube that is red", "the block which is coloured green", "the one that's purple": the colour
// moves before the noun ("the red cube"), so that the phrase reads as one mention.
void FrontRelativeColours(const Lexicon& lex, std::vector<std::string>& t) {
  const auto is_colour = [&](const std::string& w) { return std::find(lex.colours.begin(), lex.colours.end(), w) != lex.colours.end(); };
  for (std::size_t i = 0; i + 2 < t.size(); ++i) {
    if (MatchAt(t, i, lex.nouns.at("cube")) == 0 || (t[i + 1] != "that" && t[i + 1] != "which")) continue;
    std::size_t j = i + 2;
    if (j < t.size() && (t[j] == "is" || t[j] == "'s")) ++j;
    if (j < t.size() && (t[j] == "coloured" || t[j] == "colored")) ++j;
    if (j < t.size() && is_colour(t[j]) && !(j + 1 < t.size() && MatchAt(t, j + 1, lex.nouns.at("cube")) > 0)) {
      const std::string colour = t[j];
      t.erase(t.begin() + static_cast<long>(i) + 1, t.begin() + static_cast<long>(j) + 1);
      t.insert(t.begin() + static_cast<long>(i), colour);
    }
  }
  // "the cube coloured purple": the same without the pronoun.
  for (std::size_t i = 0; i + 2 < t.size(); ++i) {
    if (MatchAt(t, i, lex.nouns.at("cube")) > 0 && (t[i + 1] == "coloured" || t[i + 1] == "colored") && is_colour(t[i + 2])) {
      const std::string colour = t[i + 2];
      t.erase(t.begin() + static_cast<long>(i) + 1, t.begin() + static_cast<long>(i) + 3);
      t.insert(t.begin() + static_cast<long>(i), colour);
    }
  }
}

// True when a clause of an instruction is negated ("don't drop it", "without disturbing ..."):
// it asks for nothing to be done.
bool NegatedClause(const Lexicon& lex, const std::vector<std::string>& t, const std::vector<Item>& items) {
  std::size_t first = t.size();  // the first verb or relation: a negation after it only qualifies it
  for (const Item& item : items) {
    if (item.type == Item::kVerb || item.type == Item::kRelation) first = std::min(first, item.pos);
  }
  for (std::size_t i = 0; i < first; ++i) {
    const std::string& w = t[i];
    if (MatchAt(t, i, lex.instruction_negations) > 0) return true;
    if (w.size() > 3 && w.compare(w.size() - 3, 3, "n't") == 0) return true;
  }
  return false;
}

// A segment of the instruction between clause boundaries.
struct Segment {
  std::vector<std::string> tokens;
  bool before = false;  // started with a "before" word
  bool after = false;   // started with an "after" word
  bool sequenced = false;  // started with a sequencing word
  bool handover = false;   // an earlier clause asked for a handover ("using a handover, ...")
};

}  // namespace

InstructionParse ParseInstruction(const Lexicon& lex, std::string_view instruction, const std::vector<EnvObject>& objects) {
  InstructionParse parse;
  std::vector<std::string> tokens = Normalize(lex, instruction);
  StemVerbs(lex, tokens);
  FrontRelativeColours(lex, tokens);
  const Resolver res{lex, objects};

  // 1. Split into segments at clause breaks and sequencing words.
  std::vector<Segment> segments(1);
  for (std::size_t i = 0; i < tokens.size();) {
    if (std::find(lex.clause_breaks.begin(), lex.clause_breaks.end(), tokens[i]) != lex.clause_breaks.end()) {
      segments.emplace_back();
      ++i;
      continue;
    }
    std::size_t seq = MatchAt(tokens, i, lex.sequencing);
    // "next" starts a sequencing word and the relation "next to": the longer one wins.
    for (const auto& g : lex.relations) {
      if (MatchAt(tokens, i, g.phrases) >= seq) seq = 0;
    }
    const std::size_t bef = MatchAt(tokens, i, lex.before);
    const std::size_t aft = MatchAt(tokens, i, lex.after);
    const std::size_t n = std::max({seq, bef, aft});
    if (n > 0) {
      if (!segments.back().tokens.empty()) segments.emplace_back();
      Segment& s = segments.back();
      if (n == bef) s.before = true;
      else if (n == aft && n != seq) s.after = true;
      else s.sequenced = true;
      i += n;
      continue;
    }
    segments.back().tokens.push_back(tokens[i]);
    ++i;
  }
  // 2. Merge segments that are no clause of their own (no verb, no relation with a target) into
  //    the previous one: "the red cube, which is small, ..." or "the red and the blue cube".
  //    A relative clause ("..., which the left arm just put down, ...") joins the previous one too,
  //    and a negated clause ("don't drop it", "without disturbing the others") asks for nothing.
  //    A clause with no object and no destination ("I need two things:") is dropped, a handover
  //    it asks for ("using a handover, ...") carried to the next clause.
  std::vector<Segment> clauses;
  bool pending_handover = false;
  for (Segment& s : segments) {
    if (s.tokens.empty()) continue;
    const auto items = Scan(lex, res, s.tokens);
    const bool relative = s.tokens.front() == "which" || s.tokens.front() == "who";
    if (!clauses.empty() && ((!HasVerb(items) && !HasRelationWithTarget(items)) || relative)) {
      clauses.back().tokens.insert(clauses.back().tokens.end(), s.tokens.begin(), s.tokens.end());
      continue;
    }
    if (NegatedClause(lex, s.tokens, items)) continue;
    const bool names_something = std::any_of(items.begin(), items.end(), [](const Item& i) {
      return i.type == Item::kMention || i.type == Item::kAnaphora || i.type == Item::kRelation;
    });
    if (!names_something) {
      pending_handover = pending_handover || Contains(s.tokens, lex.handover_requests);
      continue;
    }
    s.handover = pending_handover;
    pending_handover = false;
    clauses.push_back(std::move(s));
  }
  // 3. Reorder "before X, Y" (X after Y) and "Y after X" (X first).
  for (std::size_t k = 0; k + 1 < clauses.size(); ++k) {
    if (clauses[k].before && k == 0) {
      std::swap(clauses[k], clauses[k + 1]);
      clauses[k + 1].before = false;
      ++k;
    }
  }
  for (std::size_t k = 1; k < clauses.size(); ++k) {
    if (clauses[k].after) {
      std::swap(clauses[k - 1], clauses[k]);
      clauses[k - 1].after = false;
    }
  }

  // 4. Each clause: verb + object phrase + relation phrase + reference phrase (+ arm phrase).
  std::string last_object;
  std::string last_verb;
  std::optional<std::string> last_arm;
  bool all_complete = !clauses.empty();
  std::vector<Step> steps;
  for (const Segment& clause : clauses) {
    const auto items = Scan(lex, res, clause.tokens);
    Step step;
    step.handover = clause.handover;
    std::string verb;
    std::optional<std::size_t> reference_item;
    std::optional<std::string> relation_group;
    std::optional<std::string> target_arm;
    for (std::size_t k = 0; k < items.size(); ++k) {
      const Item& it = items[k];
      if (it.type == Item::kVerb && verb.empty()) verb = it.value;
      if (it.type == Item::kArm) {
        std::string arm = it.value;
        if (arm == "other") arm = last_arm ? (*last_arm == "left" ? "right" : "left") : "";
        if (!arm.empty()) {
          if (it.arm_is_target) target_arm = arm;
          else step.arm = arm;
        }
      }
      if (!relation_group && it.type == Item::kRelation && k + 1 < items.size() &&
          (items[k + 1].type == Item::kMention || items[k + 1].type == Item::kAnaphora)) {
        relation_group = it.value;
        reference_item = k + 1;
      }
      if (!relation_group && it.type == Item::kPossessiveDirection && k > 0 && items[k - 1].type == Item::kMention) {
        relation_group = "'s " + it.value;
        reference_item = k - 1;
      }
    }
    // The object: the first mention or anaphora that is not the reference.
    std::optional<std::size_t> object_item;
    for (std::size_t k = 0; k < items.size(); ++k) {
      if (k == reference_item) continue;
      if (items[k].type == Item::kAnaphora &&
          (last_object.empty() || (reference_item && last_object == items[*reference_item].value))) {
        continue;  // nothing to refer back to
      }
      if (items[k].type == Item::kMention || items[k].type == Item::kAnaphora) {
        object_item = k;
        break;
      }
    }
    const auto name_of = [&](std::size_t k) {
      return items[k].type == Item::kAnaphora ? last_object : items[k].value;
    };
    for (const Item& it : items) {
      if (it.type == Item::kMention && std::find(parse.mentions.begin(), parse.mentions.end(), it.value) == parse.mentions.end()) {
        parse.mentions.push_back(it.value);
      }
    }
    step.object = object_item ? name_of(*object_item) : last_object;
    bool complete = !step.object.empty();
    if (object_item && items[*object_item].type == Item::kMention && !items[*object_item].resolved) {
      step.guess = true;
      step.note = "the " + step.object + " is not in the environment description";
    }
    if (verb.empty()) verb = last_verb.empty() ? "move" : last_verb;
    if (verb == "stack" && !relation_group) {
      // "stack the red cube and the blue cube": the second mention is the reference.
      for (std::size_t k = 0; k < items.size(); ++k) {
        if (items[k].type == Item::kMention && k != object_item) {
          relation_group = "on top";
          reference_item = k;
          break;
        }
      }
    }
    if (relation_group) {
      step.kind = StepKind::kMove;
      step.reference = name_of(*reference_item);
      if (relation_group->rfind("'s ", 0) == 0) {
        step.relation = relation_group->substr(3);  // a direction word gives the relation itself
        step.group = step.relation;
      } else {
        step.group = *relation_group;
      }
      if (step.reference.empty() || step.reference == step.object) complete = false;
      if (reference_item && items[*reference_item].type == Item::kMention && !items[*reference_item].resolved) {
        step.guess = true;
        step.note = "the " + step.reference + " is not in the environment description";
      }
    } else if (verb == "pick") {
      step.kind = StepKind::kPick;
    } else if (verb == "handover") {
      step.kind = StepKind::kHandover;
      step.handover = true;
      if (target_arm && !step.arm) step.arm = *target_arm == "left" ? "right" : "left";
    } else if (verb == "release") {
      step.kind = StepKind::kRelease;
    } else if (verb == "ready") {
      step.kind = StepKind::kReady;
      complete = true;
    } else {
      step.kind = StepKind::kPick;  // a move verb without a destination
      complete = false;
      step.guess = true;
      step.note = "no destination understood";
    }
    if (step.kind == StepKind::kMove && target_arm && !step.arm) step.arm = target_arm;
    if (!complete) all_complete = false;
    if (!complete && !step.guess) {
      step.guess = true;
      step.note = "clause not understood";
    }
    last_verb = verb;
    if (!step.object.empty()) last_object = step.object;
    if (step.arm) last_arm = step.arm;
    steps.push_back(step);
  }
  // 5. A fronted destination: "Next to the green cube: that is where the red cube goes" gives a
  //    move without an object followed by a clause with the object but no destination.
  for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
    Step& s = steps[k];
    Step& next = steps[k + 1];
    if (s.kind == StepKind::kMove && (s.object.empty() || s.object == s.reference) && next.kind == StepKind::kPick &&
        next.note == "no destination understood" && !next.object.empty() && next.object != s.reference) {
      s.object = next.object;
      s.guess = false;
      s.note.clear();
      if (!s.arm) s.arm = next.arm;
      steps.erase(steps.begin() + static_cast<long>(k) + 1);
    }
  }
  // 6. A pick or handover of an object followed by its move (or a pick followed by its handover)
  //    is part of that move: "pick up the red cube and put it on the blue cube".
  std::vector<bool> merged(steps.size(), false);
  for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
    const Step& s = steps[k];
    Step& next = steps[k + 1];
    if ((s.kind == StepKind::kPick || s.kind == StepKind::kHandover) &&
        (next.kind == StepKind::kMove || next.kind == StepKind::kHandover) && next.object == s.object &&
        !s.object.empty()) {
      next.handover = next.handover || s.handover;
      if (!next.arm) next.arm = s.arm;
      merged[k] = true;
    }
  }
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (!merged[k]) parse.steps.push_back(steps[k]);
  }
  (void)all_complete;
  parse.understood = !parse.steps.empty() &&
                     std::none_of(parse.steps.begin(), parse.steps.end(), [](const Step& s) { return s.guess; });
  return parse;
}

namespace {

// A length in the tokens ("8 cm", "8cm", "0.08 m"), m, and its token index; searched from `from`.
std::optional<std::pair<double, std::size_t>> FindLength(const Lexicon& lex, const std::vector<std::string>& t,
                                                         std::size_t from = 0) {
  for (std::size_t i = from; i < t.size(); ++i) {
    const std::string& w = t[i];
    if (w.empty() || !(std::isdigit(static_cast<unsigned char>(w[0])) || w[0] == '.')) continue;
    char* end = nullptr;
    const double value = std::strtod(w.c_str(), &end);
    std::string unit(end);
    if (unit.empty() && i + 1 < t.size()) unit = t[i + 1];
    const auto u = lex.units.find(unit);
    if (u != lex.units.end()) return std::make_pair(value * u->second, i);
  }
  return std::nullopt;
}

std::string OppositeRelation(const std::string& relation) {
  if (relation == "left_of") return "right_of";
  if (relation == "right_of") return "left_of";
  if (relation == "in_front_of") return "behind";
  if (relation == "behind") return "in_front_of";
  return "";
}

// One sentence of feedback, read: its tokens, items, clauses, and the roles of its mentions.
struct FeedbackSentence {
  std::vector<std::string> t;
  std::vector<Item> items;
  std::vector<int> clause;  // clause number of every token (commas, colons, dashes and "but" separate)

  bool Has(const std::vector<Phrase>& phrases) const { return Contains(t, phrases); }
  // The first index at which one of `phrases` starts, or npos.
  std::size_t Find(const std::vector<Phrase>& phrases, std::size_t from = 0) const {
    for (std::size_t i = from; i < t.size(); ++i) {
      if (MatchAt(t, i, phrases) > 0) return i;
    }
    return std::string::npos;
  }
  // True when one of `phrases` starts in token i's clause before it.
  bool InClauseBefore(const std::vector<Phrase>& phrases, std::size_t i, std::size_t window = 64) const {
    for (std::size_t j = i > window ? i - window : 0; j < i && j < t.size(); ++j) {
      if (clause[j] == clause[i] && MatchAt(t, j, phrases) > 0) return true;
    }
    return false;
  }
};

FeedbackSentence ReadSentence(const Lexicon& lex, const Resolver& res, std::vector<std::string> t) {
  FeedbackSentence s;
  s.t = std::move(t);
  s.items = Scan(lex, res, s.t);
  int c = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const std::string& w = s.t[i];
    const bool but = w == "but" && !(i > 0 && (s.t[i - 1] == "anywhere" || s.t[i - 1] == "everywhere"));
    if (w == "," || w == ":" || but) ++c;
    s.clause.push_back(c);
  }
  return s;
}

bool EndsInNt(const std::string& w) { return w.size() > 3 && w.compare(w.size() - 3, 3, "n't") == 0 && w != "can't"; }

// Negated: a negation in the same clause shortly before token i ("not on its right", "isn't the one").
bool Negated(const Lexicon& lex, const FeedbackSentence& s, std::size_t i) {
  for (std::size_t j = i > 5 ? i - 5 : 0; j < i; ++j) {
    if (s.clause[j] != s.clause[i]) continue;
    if (MatchAt(s.t, j, lex.negations) > 0 || EndsInNt(s.t[j])) return true;
  }
  for (std::size_t j = i + 1; j < s.t.size() && j < i + 6; ++j) {  // "the left side is off limits"
    if (s.clause[j] == s.clause[i] && MatchAt(s.t, j, lex.post_negations) > 0) return true;
  }
  return false;
}

// An imperative clause: it starts (after "please", "just", ...) with a verb.
bool Imperative(const Lexicon& lex, const FeedbackSentence& s, std::size_t i) {
  std::size_t start = 0;
  while (start < i && s.clause[start] != s.clause[i]) ++start;
  while (start < s.t.size() && (s.t[start] == "," || s.t[start] == ":")) ++start;
  for (std::size_t n = MatchAt(s.t, start, lex.imperative_leads); n > 0; n = MatchAt(s.t, start, lex.imperative_leads)) start += n;
  for (const Item& item : s.items) {
    if (item.pos == start) return item.type == Item::kVerb;
  }
  return false;
}

// A relation said in a sentence: an unambiguous relation phrase or a direction word.
struct RelationMention {
  std::size_t pos = 0, len = 0;
  std::string relation;
};

std::vector<RelationMention> Relations(const Lexicon& lex, const FeedbackSentence& s) {
  // Arm phrases, object mentions and cue phrases ("left out", "that arm") are not relations.
  std::vector<bool> taken(s.t.size(), false);
  for (const Item& item : s.items) {
    if (item.type == Item::kArm || item.type == Item::kMention) {
      for (std::size_t k = item.pos; k < item.pos + item.len && k < taken.size(); ++k) taken[k] = true;
    }
  }
  for (const auto* cues : {&lex.missing_step_cues, &lex.arm_references, &lex.wrong_object_cues}) {
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      for (std::size_t k = i, n = MatchAt(s.t, i, *cues); k < i + n; ++k) taken[k] = true;
    }
  }
  const auto mention_at = [&](std::size_t i) {
    return std::any_of(s.items.begin(), s.items.end(),
                       [&](const Item& item) { return item.type == Item::kMention && item.pos >= i && item.pos <= i + 1; });
  };
  std::vector<RelationMention> out;
  for (std::size_t i = 0; i < s.t.size();) {
    RelationMention best{i, 0, ""};
    for (const auto& g : lex.relations) {
      if (g.readings.size() != 1) continue;
      const std::size_t n = MatchAt(s.t, i, g.phrases);
      // A bare "on", "over" or "above" is a relation in feedback only before an object ("on the red one").
      const bool bare = g.readings[0] == "on_top" && n == 1 && s.t[i] != "onto" && s.t[i] != "atop";
      if (n > best.len && (!bare || mention_at(i + 1))) best = {i, n, g.readings[0]};
    }
    for (const auto& [r, ps] : lex.direction_words) {
      const std::size_t n = MatchAt(s.t, i, ps);
      if (n > best.len) best = {i, n, r};
    }
    if (best.len == 0 || taken[i]) {
      ++i;
      continue;
    }
    // "right behind it", "right next to": "right" only stresses the relation after it.
    if (best.relation == "right_of" && best.len == 1 && i + 1 < s.t.size()) {
      bool another = false;
      for (const auto& g : lex.relations) another = another || MatchAt(s.t, i + 1, g.phrases) > 0;
      for (const auto& [r, ps] : lex.direction_words) another = another || MatchAt(s.t, i + 1, ps) > 0;
      if (another) {
        ++i;
        continue;
      }
    }
    out.push_back(best);
    i += best.len;
  }
  return out;
}

// The named mention right after token `end` (a relation's reference: "left of the blue cube").
std::optional<std::string> MentionAfter(const FeedbackSentence& s, std::size_t end) {
  for (const Item& item : s.items) {
    if (item.type == Item::kMention && item.pos >= end && item.pos <= end + 2) return item.value;
  }
  return std::nullopt;
}

// Whether an item is a relation's reference (a mention right after a relation phrase or word).
bool IsReference(const FeedbackSentence& s, const std::vector<RelationMention>& relations, const Item& item) {
  // "the other side of the blue cube", "the left of it": after "of" (and "the").
  if (item.pos > 0 && (s.t[item.pos - 1] == "of" || (item.pos > 1 && s.t[item.pos - 1] == "the" && s.t[item.pos - 2] == "of"))) {
    return true;
  }
  // After any relation phrase, an ambiguous one ("next to the red cube") included.
  for (const Item& r : s.items) {
    if (r.type == Item::kRelation && item.pos >= r.pos + r.len && item.pos <= r.pos + r.len + 1) return true;
  }
  return std::any_of(relations.begin(), relations.end(), [&](const RelationMention& r) {
    return item.pos >= r.pos + r.len && item.pos <= r.pos + r.len + 2;
  });
}

// The target shift an offset sentence asks for (frame axes, m), or nullopt without an offset.
std::optional<Point> OffsetOf(const Lexicon& lex, const FeedbackSentence& s) {
  std::optional<Point> shift;
  for (auto l = FindLength(lex, s.t); l; l = FindLength(lex, s.t, l->second + 1)) {
    const auto next = FindLength(lex, s.t, l->second + 1);
    // The direction of this length: after it up to the next length ("2 cm to the left"), else just
    // before it in its clause ("too far left by 3 cm"); a sideways word wins over "further"
    // ("2 cm further left").
    const auto direction_in = [&](std::size_t from, std::size_t to) -> std::optional<std::pair<double, double>> {
      std::optional<std::pair<double, double>> found, sideways;
      for (std::size_t i = from; i < to; ++i) {
        std::size_t best = 0;
        std::pair<double, double> d{0.0, 0.0};
        for (const auto& [name, entry] : lex.offsets) {
          if (const std::size_t n = MatchAt(s.t, i, entry.second); n > best) {
            best = n;
            d = entry.first;
          }
        }
        if (best == 0) continue;
        if (d.second != 0.0 && !sideways) sideways = d;
        if (!found) found = d;
        i += best - 1;
      }
      return sideways ? sideways : found;
    };
    std::size_t stop = next ? next->second : s.t.size();
    for (std::size_t k = l->second + 1; k < stop; ++k) {
      if (s.clause[k] != s.clause[l->second]) stop = k;  // "about 9 cm away, not to the right of it"
    }
    auto direction = direction_in(l->second + 1, stop);
    if (!direction) {
      std::size_t start = l->second;
      while (start > 0 && s.clause[start - 1] == s.clause[l->second] && !std::isdigit(static_cast<unsigned char>(s.t[start - 1][0]))) --start;
      direction = direction_in(start, l->second);
    }
    if (!direction) continue;
    // A description says where the object is (the target moves the other way); an imperative
    // says where to move it.
    const double sign = Imperative(lex, s, l->second) ? 1.0 : -1.0;
    if (!shift) shift = Point{};
    shift->x += sign * direction->first * l->first;
    shift->y += sign * direction->second * l->first;
  }
  return shift;
}

// Preference statements: "<word> ... (I) mean ... <direction>", "when I say <word>, put it <direction>".
// `pending` carries a word named without its meaning to the line's next sentence ("That's not what
// I meant by 'beside'. To me it means on its right."); a statement that uses it clears it.
bool ReadPreference(const Lexicon& lex, const FeedbackSentence& s, FeedbackKnowledge& kb, std::optional<std::string>& pending) {
  const std::vector<std::string>& t = s.t;
  std::size_t marker = t.size(), marker_len = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (const std::size_t n = MatchAt(t, i, lex.preference_markers); n > 0) {
      marker = i;
      marker_len = n;
      break;
    }
  }
  // "when I say alongside, put it on the left": the word follows "say", the meaning the word.
  std::size_t say = t.size();
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (t[i] == "i" && t[i + 1] == "say") say = i + 2;
  }
  std::string group;
  std::size_t group_end = 0;
  const std::size_t limit = marker < t.size() ? marker : (say < t.size() ? t.size() : 0);
  // The word is the relation phrase nearest before the marker ("not to the right of it: to me
  // 'beside' means ..."), or the first one after "say".
  std::size_t group_start = 0;
  for (std::size_t i = say < t.size() ? say : 0; i < limit; ++i) {
    for (const auto& g : lex.relations) {
      const std::size_t n = MatchAt(t, i, g.phrases);
      if (n == 0 || i + n > limit) continue;
      if (!group.empty() && say < t.size()) continue;  // after "say", the first phrase is the word
      if (group.empty() || i > group_start || (i == group_start && i + n > group_end)) {
        group = g.group;
        group_start = i;
        group_end = i + n;
      }
    }
    if (!group.empty() && say < t.size()) break;
  }
  // Without a word whose meaning it states this is no preference ("I meant on top of the green
  // cube" asks for a relation), unless the sentence before named the word.
  std::size_t from = marker < t.size() ? marker + marker_len : group_end;
  // "what I meant by 'beside' (is on its left)": the word right after "by", after the marker.
  if (group.empty() && from + 1 < t.size() && marker < t.size() && t[from] == "by") {
    for (const auto& g : lex.relations) {
      if (const std::size_t n = MatchAt(t, from + 1, g.phrases); n > 0 && from + 1 + n > group_end) {
        group = g.group;
        group_end = from + 1 + n;
      }
    }
    if (!group.empty()) from = group_end;
  }
  if (group.empty() && pending && marker < t.size()) group = *pending;
  if (group.empty()) return false;
  std::optional<std::string> direction;
  bool negated = false;
  for (const RelationMention& r : Relations(lex, s)) {
    if (r.pos < from) continue;
    direction = r.relation;
    negated = Negated(lex, s, r.pos);
    break;
  }
  auto length = FindLength(lex, t, from);
  if (!length && marker < t.size()) length = FindLength(lex, t);  // "about 9 cm is what I mean"
  const std::string key = group.empty() ? "*" : group;
  if (direction && !negated) kb.preference[key] = *direction;
  if (direction && negated) kb.excluded[key].insert(*direction);
  if (length) {
    bool within = false;
    for (std::size_t i = 0; i < length->second; ++i) within = within || MatchAt(t, i, lex.distance_words) > 0;
    // "within 8 cm": aim well inside the bound, but keep the cubes apart (centres >= 6 cm).
    kb.distance[key] = within ? std::max(0.06, std::min(0.09, length->first - 0.015)) : length->first;
  }
  const bool stated = direction.has_value() || length.has_value();
  if (stated) pending.reset();
  else if (marker < t.size()) pending = group;
  return stated;
}

}  // namespace

void ReadFeedback(const Lexicon& lex, const std::vector<std::string>& lines, const std::vector<EnvObject>& objects,
                  const std::string& last_object, const PlanContext& plan, FeedbackKnowledge& kb) {
  const Resolver res{lex, objects};
  std::string it_object = last_object;
  for (const std::string& line : lines) {
    // Sentences: split at . ; ! ? tokens. A modal "can" is no can.
    std::vector<std::string> all = Normalize(lex, line);
    StemVerbs(lex, all);
    const bool shortfall_line = Contains(all, lex.shortfall_words);
    const bool missing_line = Contains(all, lex.missing_step_cues);
    const bool handover_line = Contains(all, lex.handover_requests);
    std::vector<std::vector<std::string>> sentences(1);
    for (const auto& w : all) {
      if (w == "." || w == ";" || w == "!" || w == "?") sentences.emplace_back();
      else sentences.back().push_back(w);
    }
    std::optional<std::string> line_reference;  // the last named reference of the line
    std::optional<std::string> rejected;        // an object said to be the wrong one, waiting for the right one
    std::set<std::string> line_objects;         // what the line's sentences are about
    std::optional<std::string> pending_word;    // a word whose meaning the next sentence may state
    for (auto& tokens : sentences) {
      if (tokens.empty()) continue;
      const FeedbackSentence s = ReadSentence(lex, res, std::move(tokens));
      const std::vector<RelationMention> relations = Relations(lex, s);
      // The object: the first mention that is no relation's reference, else what "it" is.
      std::string object;
      for (const Item& i : s.items) {
        if (object.empty() && (i.type == Item::kMention || i.type == Item::kAnaphora) && !IsReference(s, relations, i)) {
          object = i.type == Item::kAnaphora ? it_object : i.value;
        }
      }
      if (object.empty()) object = it_object;
      if (!object.empty()) line_objects.insert(object);
      const auto planned_arm = [&]() -> std::optional<std::string> {
        const auto it = plan.arm.find(object);
        return it == plan.arm.end() ? std::nullopt : std::optional<std::string>(it->second);
      };
      std::optional<std::string> arm;
      for (const Item& i : s.items) {
        if (arm || i.type != Item::kArm || Negated(lex, s, i.pos)) continue;  // "not the right arm - use the left one"
        if (i.value != "other") arm = i.value;
        else if (const auto a = planned_arm()) arm = *a == "left" ? "right" : "left";
      }
      const bool arm_reference = s.Has(lex.arm_references);
      // 1. What an ambiguous word means to the operator.
      if (ReadPreference(lex, s, kb, pending_word)) continue;
      // 2. Reach complaints ("the left arm can't reach it", "wrong arm"), handovers, drops.
      const bool handover = s.Has(lex.handover_requests) ||
                            std::any_of(s.items.begin(), s.items.end(), [](const Item& i) { return i.type == Item::kVerb && i.value == "handover"; });
      if (s.Has(lex.drop_words)) {
        kb.dropped.insert(object);
        it_object = object;
        continue;
      }
      if (s.Has(lex.reach_complaints) || (arm && s.Has(lex.arm_complaints)) || (arm_reference && !handover && !arm)) {
        if (!arm && (arm_reference || s.Has(lex.reach_complaints))) arm = planned_arm();
        // With a handover asked for in the line, the arm cannot reach where the object goes, not
        // the object: a handover, no arm ruled out for the pick.
        bool about_object = !handover_line;  // "can't reach the purple cube": the object itself
        for (std::size_t at = s.Find(lex.reach_complaints); at != std::string::npos && !about_object;
             at = s.Find(lex.reach_complaints, at + 1)) {
          for (const Item& i : s.items) {
            const bool names = (i.type == Item::kMention && i.value == object) || i.type == Item::kAnaphora;
            about_object = about_object || (names && i.pos > at && i.pos <= at + MatchAt(s.t, at, lex.reach_complaints) + 2);
          }
        }
        if (arm && about_object) kb.unreachable.insert({*arm, object});
        if (handover_line) kb.force_handover.insert(object);
        if (handover) kb.force_handover.insert(object);
        it_object = object;
        continue;
      }
      if (handover) {
        kb.force_handover.insert(object);
        it_object = object;
        continue;
      }
      // 3. An arm asked for ("use the left arm", "right arm for this one").
      if (arm && (s.Has(lex.arm_requests) || relations.empty())) kb.arm_for[object] = *arm;
      // 4. Lengths: a shortfall, an offset, or the distance between the centres.
      if (const auto length = FindLength(lex, s.t)) {
        const auto offset = OffsetOf(lex, s);
        const bool sideways = std::any_of(s.t.begin(), s.t.end(), [](const std::string& w) {
          return w == "left" || w == "right" || w == "arms" || w == "robots" || w == "robot" || w == "you";
        });
        if (shortfall_line && !sideways) {
          kb.shortfall[object] = length->first;
        } else if (s.Has(lex.distance_cues) && !sideways && !offset) {
          bool within = false;
          for (std::size_t i = 0; i < length->second; ++i) within = within || MatchAt(s.t, i, lex.distance_words) > 0;
          kb.distance["*"] = within ? std::max(0.06, std::min(0.09, length->first - 0.015)) : length->first;
        } else if (offset) {
          Point& shift = kb.target_shift[object];
          shift.x += offset->x;
          shift.y += offset->y;
        } else {  // "I want it on the left, about 9 cm away": a distance, and the relation read below
          std::optional<double> wanted;
          for (auto l = FindLength(lex, s.t); l; l = FindLength(lex, s.t, l->second + 1)) {
            if (!wanted || (l->second > 0 && s.t[l->second - 1] == "about")) wanted = l->first;
            if (l->second > 0 && s.t[l->second - 1] == "about") break;
          }
          if (wanted) kb.distance["*"] = *wanted;
        }
        if (shortfall_line || offset || (relations.empty() && !s.Has(lex.flip_phrases))) {
          it_object = object;
          continue;
        }
      }
      // 5. The wrong object moved: "not that one, the green cube", "you moved the blue cube, I
      //    meant the red one". Named (resolved) mentions that are no reference; a mention right
      //    after "you moved" or negated is the wrong one, another one the one meant.
      struct Named {
        std::string name;
        bool negated = false, wrongly_moved = false;
      };
      std::vector<Named> named;
      bool negated_pointer = false;  // "not that one", "not this block"
      for (const Item& i : s.items) {
        const bool side = i.pos + i.len < s.t.size() && (s.t[i.pos + i.len] == "side" || s.t[i.pos + i.len] == "way");
        if (i.type == Item::kAnaphora && Negated(lex, s, i.pos) && !side) negated_pointer = true;
        if (i.type != Item::kMention || !i.resolved || IsReference(s, relations, i)) continue;
        bool after_doing = false;
        for (std::size_t k = i.pos > 4 ? i.pos - 4 : 0; k < i.pos; ++k) after_doing = after_doing || MatchAt(s.t, k, lex.wrong_doings) > 0;
        const bool after_instead = i.pos >= 2 && (s.t[i.pos - 1] == "of" || s.t[i.pos - 2] == "of") &&
                                   s.Find(lex.negations) != std::string::npos && s.Find(lex.negations) < i.pos;
        named.push_back({i.value, Negated(lex, s, i.pos) && !after_instead, after_doing});
      }
      const bool placement = std::any_of(s.items.begin(), s.items.end(), [&](const Item& r) {
        return r.type == Item::kRelation && MentionAfter(s, r.pos + r.len).has_value();
      }) || std::any_of(relations.begin(), relations.end(), [&](const RelationMention& r) {
        return MentionAfter(s, r.pos + r.len).has_value();
      });
      const bool cue = s.Has(lex.wrong_object_cues) || negated_pointer;
      const bool contrast = std::any_of(named.begin(), named.end(), [](const Named& n) { return n.negated || n.wrongly_moved; }) &&
                            std::any_of(named.begin(), named.end(), [](const Named& n) { return !n.negated && !n.wrongly_moved; });
      if ((!placement || rejected) && (cue || contrast || rejected || !named.empty())) {
        std::string wrong = rejected.value_or(it_object), meant;
        for (const Named& n : named) {
          if (n.negated || n.wrongly_moved) wrong = n.name;
        }
        // "you grabbed the blue cube instead of the green cube": the one after "instead of" was meant.
        const bool doing = std::any_of(named.begin(), named.end(), [](const Named& n) { return n.wrongly_moved; });
        for (const Named& n : named) {
          const bool instead = doing && n.name != wrong;
          if ((instead || (!n.negated && !n.wrongly_moved)) && n.name != wrong && meant.empty()) meant = n.name;
        }
        if (!meant.empty() && !wrong.empty() && (cue || contrast || rejected)) {
          kb.object_for[wrong] = meant;
          line_objects.insert(meant);
          rejected.reset();
          it_object = meant;
          object = meant;
          if (!placement) continue;  // "It's the red cube that goes left of the purple cube": read the placement too
        } else if (relations.empty() && (cue || std::any_of(named.begin(), named.end(), [](const Named& n) { return n.wrongly_moved; }))) {
          rejected = wrong;
        }
      }
      // 6. Relations: what the operator wants (a desire), refuses (a negation) or describes as it
      //    is now (a state, to be changed); "the other side" flips the plan's relation.
      std::optional<RelationMention> desired;
      std::optional<std::string> sentence_reference;  // the last named reference before the desired relation
      std::vector<std::string> refused;
      for (const RelationMention& r : relations) {
        const bool negated = Negated(lex, s, r.pos);
        const bool state = s.InClauseBefore(lex.state_markers, r.pos) && !s.InClauseBefore(lex.desire_markers, r.pos) &&
                           !Imperative(lex, s, r.pos);
        if (negated || state) {
          refused.push_back(r.relation);
          if (const auto after = MentionAfter(s, r.pos + r.len)) sentence_reference = *after;
        } else {
          desired = r;
        }
      }
      for (const Item& i : s.items) {  // "the other side of the blue cube"
        if (i.type == Item::kMention && IsReference(s, relations, i) && (!desired || i.pos < desired->pos) && i.value != object) {
          sentence_reference = i.value;
        }
      }
      if (missing_line) {  // "you still have to put the green cube on the red one"
        for (const RelationMention& r : relations) {
          const auto reference = MentionAfter(s, r.pos + r.len);
          if (!reference || *reference == object) continue;
          kb.missing_steps.push_back({object, r.relation, *reference});
          break;
        }
        if (!kb.missing_steps.empty() && kb.missing_steps.back().object == object) {
          it_object = object;
          continue;
        }
      }
      std::optional<std::string> reference;
      if (desired) {
        kb.relation_for[object] = desired->relation;
        reference = MentionAfter(s, desired->pos + desired->len);
        if (!reference) reference = sentence_reference ? sentence_reference : line_reference;
      } else if (const std::size_t flip = s.Find(lex.flip_phrases); flip != std::string::npos) {
        const auto planned = plan.relation.find(object);
        const std::string opposite = planned == plan.relation.end() ? "" : OppositeRelation(planned->second);
        if (!opposite.empty()) {
          kb.relation_for[object] = opposite;
          for (const Item& i : s.items) {
            if (i.type == Item::kMention && i.pos > flip && i.value != object) reference = i.value;
          }
        }
      }
      if (reference && *reference != object) kb.reference_for[object] = *reference;
      for (const std::string& r : refused) {
        if (!kb.relation_for.count(object) || kb.relation_for.at(object) != r) kb.excluded[object].insert(r);
      }
      for (const RelationMention& r : relations) {
        if (const auto after = MentionAfter(s, r.pos + r.len); after && *after != object) line_reference = *after;
      }
      if (sentence_reference) line_reference = sentence_reference;
      it_object = object;
    }
    if (!line_objects.empty()) kb.last_line_objects = line_objects;
  }
}

double InstructionSimilarity(const Lexicon& lex, std::string_view a, std::string_view b, bool mask_objects) {
  const auto words = [&](std::string_view text) {
    std::set<std::string> out;
    for (const auto& w : Normalize(lex, text)) {
      if (w.size() == 1 && !std::isalnum(static_cast<unsigned char>(w[0]))) continue;
      bool object_word = std::find(lex.colours.begin(), lex.colours.end(), w) != lex.colours.end();
      for (const auto& [c, ps] : lex.nouns) {
        for (const auto& p : ps) object_word = object_word || (p.size() == 1 && p[0] == w);
      }
      if (w == "the" || w == "a" || w == "an") continue;
      out.insert(object_word && mask_objects ? "<object>" : w);
    }
    return out;
  };
  const auto wa = words(a), wb = words(b);
  if (wa.empty() || wb.empty()) return 0.0;
  std::size_t common = 0;
  for (const auto& w : wa) common += wb.count(w);
  return static_cast<double>(common) / static_cast<double>(wa.size() + wb.size() - common);
}

}  // namespace kecra::planner
