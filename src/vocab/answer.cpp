#include "kecra/vocab/answer.hpp"

namespace kecra::vocab {

std::string AnswerTooLongProblem() {
  return "the answer is longer than " + std::to_string(kMaxAnswerBytes) + " bytes, the most one answer may be; answer with the JSON alone";
}

std::optional<std::string> AnswerTooLong(std::string_view answer) {
  if (answer.size() <= kMaxAnswerBytes) return std::nullopt;
  return AnswerTooLongProblem();
}

std::string KeptAnswer(std::string answer) {
  if (answer.size() <= kMaxAnswerBytes) return answer;
  const std::size_t length = answer.size();
  std::size_t cut = kMaxAnswerBytes;
  while (cut > 0 && (static_cast<unsigned char>(answer[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
  answer.resize(cut);
  answer += "\n[kecra: the answer was " + std::to_string(length) + " bytes; it is cut at " + std::to_string(kMaxAnswerBytes) + "]";
  return answer;
}

}  // namespace kecra::vocab
