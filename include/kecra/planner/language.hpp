// The reference planner's small grammar: an instruction is split into clauses at sequencing
// words; each clause is verb + object phrase + relation phrase (+ reference phrase, + arm phrase).
// Feedback sentences are read for preferences ("by beside I mean on its left"), reach complaints,
// handover requests, relation corrections and distance corrections.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "kecra/planner/lexicon.hpp"
#include "kecra/planner/prompt.hpp"

namespace kecra::planner {

// What one clause asks for.
enum class StepKind { kMove, kPick, kHandover, kRelease, kReady };

// One step of an instruction: move `object` `relation` `reference` (a move is pick + place).
struct Step {
  StepKind kind = StepKind::kMove;
  std::string object;          // environment name, or the words as written if no object matched
  std::string group;           // relation group as written ("beside"); empty if none
  std::string relation;        // resolved relation (on_top, left_of, ...); empty until resolved
  std::string reference;       // environment name of the reference object
  std::optional<std::string> arm;  // "left"/"right" if the clause names an arm
  bool handover = false;       // the instruction asks for a handover of this object
  bool guess = false;          // a part of this step was guessed
  std::string note;            // why it is a guess, or where a reading came from
};

// The steps of an instruction, in execution order.
struct InstructionParse {
  std::vector<Step> steps;
  bool understood = false;  // every clause gave a complete step
  std::vector<std::string> mentions;  // object names in order of mention (for example mapping)
};

// Parses `instruction` against the objects of the environment (names matched by colour and
// noun). With `objects` empty, mentions keep their written names ("green cube").
InstructionParse ParseInstruction(const Lexicon& lexicon, std::string_view instruction,
                                  const std::vector<EnvObject>& objects);

// What the feedback (and the examples' feedback) says.
// A move the operator says is still to do: `object` `relation` `reference`.
struct MissingStep {
  std::string object, relation, reference;
};

struct FeedbackKnowledge {
  std::map<std::string, std::string> preference;  // relation group -> relation ("beside" -> left_of)
  std::map<std::string, double> distance;         // relation group -> offset, m ("next to" -> 0.065)
  std::set<std::pair<std::string, std::string>> unreachable;  // (arm, object)
  std::set<std::string> force_handover;            // objects to hand over
  std::map<std::string, std::string> arm_for;      // object -> arm asked for
  std::map<std::string, std::string> relation_for; // object -> relation asked for
  std::map<std::string, std::string> reference_for;  // object -> reference asked for
  std::map<std::string, std::set<std::string>> excluded;  // object or group -> relations refused
  std::map<std::string, Point> target_shift;       // object -> shift of its target, m (frame axes)
  std::map<std::string, double> shortfall;         // object -> m it stopped short of its target
  std::set<std::string> dropped;                   // objects said to have dropped
  std::map<std::string, std::string> object_for;   // object moved by mistake -> the object meant
  std::vector<MissingStep> missing_steps;           // moves the operator says are still to do
  std::set<std::string> last_line_objects;          // the objects the latest feedback line is about
};

// What the plan being corrected does with each object (from the approved task list, or the
// rejected one the prompt shows): what "the other side", "that arm" refer to.
struct PlanContext {
  std::map<std::string, std::string> relation;  // object -> relation of its last placement
  std::map<std::string, std::string> arm;       // object -> arm that picks it
};

// Reads feedback sentences into `knowledge` (later sentences override earlier ones).
// `last_object` is the object "it" refers to when a sentence names none.
void ReadFeedback(const Lexicon& lexicon, const std::vector<std::string>& lines,
                  const std::vector<EnvObject>& objects, const std::string& last_object,
                  const PlanContext& plan, FeedbackKnowledge& knowledge);

// Jaccard similarity of two instructions' words, with object words (colours, nouns) masked
// unless `mask_objects` is false.
double InstructionSimilarity(const Lexicon& lexicon, std::string_view a, std::string_view b, bool mask_objects = true);

}  // namespace kecra::planner
