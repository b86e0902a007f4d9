// The bound on one model answer (docs/limits.md): what the agent keeps of an answer, and the
// problem the task-list and pose-list readers report for one over the bound.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace kecra::vocab {

// The most bytes of one model answer that are read, stored and shown again: a Table 1 answer is
// a few KB; a longer one is a broken answer, not a plan.
inline constexpr std::size_t kMaxAnswerBytes = 64 * 1024;

// The problem with an answer longer than kMaxAnswerBytes, worded for the model and for people.
std::string AnswerTooLongProblem();
// AnswerTooLongProblem() for an answer longer than kMaxAnswerBytes; nullopt for one within it.
std::optional<std::string> AnswerTooLong(std::string_view answer);

// The answer as the agent keeps it: whole when within kMaxAnswerBytes, else its first bytes (cut
// at a UTF-8 character boundary) and a last line saying how long it was, so that it stays over
// the bound and every reader refuses it.
std::string KeptAnswer(std::string answer);

}  // namespace kecra::vocab
