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

// A segment of the instruction between clause boundaries.
struct Segment {
  std::vector<std::string> tokens;
  bool before = false;  // started with a "before" word
  bool after = false;   // started with an "after" word
  bool sequenced = false;  // started with a sequencing word
};

}  // namespace

InstructionParse ParseInstruction(const Lexicon& lex, std::string_view instruction, const std::vector<EnvObject>& objects) {
  InstructionParse parse;
  std::vector<std::string> tokens = Normalize(lex, instruction);
  StemVerbs(lex, tokens);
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
  std::vector<Segment> clauses;
  for (Segment& s : segments) {
    if (s.tokens.empty()) continue;
    const auto items = Scan(lex, res, s.tokens);
    if (!clauses.empty() && !HasVerb(items) && !HasRelationWithTarget(items)) {
      clauses.back().tokens.insert(clauses.back().tokens.end(), s.tokens.begin(), s.tokens.end());
      continue;
    }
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

// The relation a feedback fragment names: a direction word or an unambiguous relation phrase,
// skipping negated ones; returns (relation, was_negated).
std::optional<std::pair<std::string, bool>> FindDirection(const Lexicon& lex, const std::vector<std::string>& t,
                                                          std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to && i < t.size(); ++i) {
    std::size_t best = 0;
    std::string rel;
    for (const auto& g : lex.relations) {
      if (g.readings.size() != 1) continue;
      const std::size_t n = MatchAt(t, i, g.phrases);
      if (n > best && !(g.readings[0] == "on_top" && n == 1 && t[i] != "onto" && t[i] != "atop")) {
        best = n;
        rel = g.readings[0];
      }
    }
    for (const auto& [r, ps] : lex.direction_words) {
      const std::size_t n = MatchAt(t, i, ps);
      if (n > best) {
        best = n;
        rel = r;
      }
    }
    if (best == 0) continue;
    bool negated = false;
    for (std::size_t j = from; j < i; ++j) {  // "not on its right", "wrong side: it is to the right of"
      if (MatchAt(t, j, lex.negations) > 0 || (t[j].size() > 3 && t[j].compare(t[j].size() - 3, 3, "n't") == 0)) {
        negated = true;
      }
    }
    return std::make_pair(rel, negated);
  }
  return std::nullopt;
}

// A length in the tokens ("8 cm", "8cm", "0.08 m"), m; searched from `from`.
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

}  // namespace

void ReadFeedback(const Lexicon& lex, const std::vector<std::string>& lines, const std::vector<EnvObject>& objects,
                  const std::string& last_object, FeedbackKnowledge& kb) {
  const Resolver res{lex, objects};
  std::string it_object = last_object;
  for (const std::string& line : lines) {
    // Sentences: split at . ; ! ? tokens.
    std::vector<std::vector<std::string>> sentences(1);
    std::vector<std::string> all = Normalize(lex, line);
    StemVerbs(lex, all);
    for (const auto& w : all) {
      if (w == "." || w == ";" || w == "!" || w == "?") sentences.emplace_back();
      else sentences.back().push_back(w);
    }
    for (const auto& t : sentences) {
      if (t.empty()) continue;
      const auto items = Scan(lex, res, t);
      std::string object;
      std::optional<std::string> arm;
      for (const Item& i : items) {
        if (object.empty() && (i.type == Item::kMention || i.type == Item::kAnaphora)) {
          object = i.type == Item::kAnaphora ? it_object : i.value;
        }
        if (!arm && i.type == Item::kArm && i.value != "other") arm = i.value;
      }
      if (object.empty()) object = it_object;
      // 1. A preference: "<phrase> ... (I) mean ... <direction>".
      std::size_t marker = t.size(), marker_len = 0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (const std::size_t n = MatchAt(t, i, lex.preference_markers); n > 0) {
          marker = i;
          marker_len = n;
          break;
        }
      }
      if (marker < t.size()) {
        std::string group;
        std::size_t group_len = 0;
        for (std::size_t i = 0; i < marker; ++i) {
          for (const auto& g : lex.relations) {
            const std::size_t n = MatchAt(t, i, g.phrases);
            if (n > 0 && i + n <= marker && n >= group_len) {
              group = g.group;
              group_len = n;
            }
          }
        }
        const auto dir = FindDirection(lex, t, marker + marker_len, t.size());
        auto length = FindLength(lex, t, marker + marker_len);
        if (!length) length = FindLength(lex, t);  // "about 9 cm is what I mean"
        const std::string key = group.empty() ? "*" : group;
        if (dir && !dir->second) kb.preference[key] = dir->first;
        if (dir && dir->second) kb.excluded[key].insert(dir->first);
        if (length) {
          bool within = false;
          for (std::size_t i = marker; i < length->second; ++i) within = within || MatchAt(t, i, lex.distance_words) > 0;
          // "within 8 cm": aim well inside the bound, but keep the cubes apart (centres >= 6 cm).
          kb.distance[key] = within ? std::max(0.06, std::min(0.09, length->first - 0.015)) : length->first;
        }
        if (dir || length) continue;
      }
      // 2. Reach complaints and handover requests.
      const bool complaint = Contains(t, lex.reach_complaints);
      const bool handover = Contains(t, lex.handover_requests);
      if (complaint && arm) kb.unreachable.insert({*arm, object});
      if (complaint || handover) {
        if (handover || complaint) kb.force_handover.insert(object);
        it_object = object;
        continue;
      }
      // 3. Drops.
      if (Contains(t, lex.drop_words)) {
        kb.dropped.insert(object);
        it_object = object;
        continue;
      }
      // 4. An arm asked for.
      if (arm && Contains(t, lex.arm_requests)) {
        kb.arm_for[object] = *arm;
        it_object = object;
        continue;
      }
      // 5. A distance correction: "3 cm short of ...", "2.5 cm towards the arms and 1.0 cm to the
      //    right" (where the object is against where it should be), or a distance along a relation
      //    ("it is 4 cm to the left of the blue cube; ... about 9 cm").
      if (const auto first_length = FindLength(lex, t)) {
        if (Contains(t, lex.shortfall_words)) {
          kb.shortfall[object] = first_length->first;
        } else if (std::adjacent_find(items.begin(), items.end(), [](const Item& a, const Item& b) {
                     return a.type == Item::kRelation && b.type == Item::kMention;
                   }) != items.end()) {
          std::optional<double> wanted;
          for (auto l = FindLength(lex, t); l; l = FindLength(lex, t, l->second + 1)) {
            if (!wanted || (l->second > 0 && t[l->second - 1] == "about")) wanted = l->first;
            if (l->second > 0 && t[l->second - 1] == "about") break;
          }
          if (wanted) kb.distance["*"] = *wanted;
        } else {
          // A sentence with a verb asks for a move that way; one without describes the error.
          const double sign = HasVerb(items) && !Contains(t, lex.overshoot_words) ? 1.0 : -1.0;
          for (auto l = FindLength(lex, t); l; l = FindLength(lex, t, l->second + 1)) {
            for (std::size_t i = l->second + 1; i < t.size() && i < l->second + 8; ++i) {
              const auto d = lex.offset_directions.find(t[i]);
              if (d == lex.offset_directions.end()) continue;
              Point& shift = kb.target_shift[object];
              shift.x += sign * d->second.first * l->first;
              shift.y += sign * d->second.second * l->first;
              break;
            }
          }
        }
        it_object = object;
        continue;
      }
      // 6. A relation correction: "it should be to the left of the blue cube", "not on its right".
      if (const auto dir = FindDirection(lex, t, 0, t.size())) {
        if (dir->second) {
          kb.excluded[object].insert(dir->first);
        } else {
          kb.relation_for[object] = dir->first;
          for (std::size_t k = 0; k + 1 < items.size(); ++k) {
            if (items[k].type == Item::kRelation && items[k + 1].type == Item::kMention && items[k + 1].value != object) {
              kb.reference_for[object] = items[k + 1].value;
              break;
            }
          }
        }
      }
      it_object = object;
    }
  }
}

double InstructionSimilarity(const Lexicon& lex, std::string_view a, std::string_view b) {
  const auto words = [&](std::string_view text) {
    std::set<std::string> out;
    for (const auto& w : Normalize(lex, text)) {
      if (w.size() == 1 && !std::isalnum(static_cast<unsigned char>(w[0]))) continue;
      bool object_word = std::find(lex.colours.begin(), lex.colours.end(), w) != lex.colours.end();
      for (const auto& [c, ps] : lex.nouns) {
        for (const auto& p : ps) object_word = object_word || (p.size() == 1 && p[0] == w);
      }
      if (w == "the" || w == "a" || w == "an") continue;
      out.insert(object_word ? "<object>" : w);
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
