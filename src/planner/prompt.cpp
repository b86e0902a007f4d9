#include "kecra/planner/prompt.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <sstream>

#include "kecra/core/text.hpp"

namespace kecra::planner {
namespace {

std::vector<std::string> Lines(std::string_view text) {
  std::vector<std::string> out;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// "## Name" sections of a user message: lower-case name -> body (trimmed).
std::map<std::string, std::string> Sections(std::string_view text) {
  std::map<std::string, std::string> out;
  std::string current;
  std::string body;
  bool any = false;
  for (const std::string& line : Lines(text)) {
    if (line.rfind("## ", 0) == 0) {
      if (any) out[current] = Trim(body);
      current = Lower(Trim(line.substr(3)));
      body.clear();
      any = true;
    } else if (any) {
      body += line + "\n";
    }
  }
  if (any) out[current] = Trim(body);
  return out;
}

bool IsNone(const std::string& text) {
  const std::string t = Lower(Trim(text));
  return t.empty() || t == "none" || t == "none." || t == "(none)" || t == "-" || t == "n/a" ||
         t == "no feedback" || t == "no feedback yet." || t == "no feedback yet" || t == "no examples" ||
         t == "no examples." || t == "(no examples)" || t == "(no feedback)";
}

// Strips a list marker ("- ", "* ", "1. ", "2) ") from a line.
std::string StripMarker(const std::string& line) {
  std::string t = Trim(line);
  if (t.rfind("- ", 0) == 0 || t.rfind("* ", 0) == 0) return Trim(t.substr(2));
  std::size_t i = 0;
  while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
  if (i > 0 && i + 1 < t.size() && (t[i] == '.' || t[i] == ')') && t[i + 1] == ' ') return Trim(t.substr(i + 2));
  return t;
}

// Parses "(a, b, c)" that ends right before position `end` of `line`.
std::optional<Point> TupleBefore(const std::string& line, std::size_t end) {
  const std::size_t close = line.rfind(')', end);
  if (close == std::string::npos) return std::nullopt;
  const std::size_t open = line.rfind('(', close);
  if (open == std::string::npos) return std::nullopt;
  std::string inner = line.substr(open + 1, close - open - 1);
  std::replace(inner.begin(), inner.end(), ',', ' ');
  std::istringstream in(inner);
  Point p;
  if (!(in >> p.x >> p.y >> p.z)) return std::nullopt;
  return p;
}

// The number right before " m <word>" at or after `from`, e.g. "0.051 m long".
std::optional<double> NumberBefore(const std::string& line, const std::string& marker) {
  const std::size_t at = line.find(marker);
  if (at == std::string::npos) return std::nullopt;
  std::size_t start = at;
  while (start > 0 && (std::isdigit(static_cast<unsigned char>(line[start - 1])) || line[start - 1] == '.' ||
                       line[start - 1] == '-')) {
    --start;
  }
  if (start == at) return std::nullopt;
  return std::strtod(line.substr(start, at - start).c_str(), nullptr);
}

}  // namespace

const EnvObject* PromptView::Find(std::string_view name) const {
  for (const EnvObject& o : objects) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

std::optional<EnvObject> ParseEnvironmentLine(std::string_view raw) {
  std::string line = StripMarker(std::string(raw));
  if (line.rfind("The ", 0) != 0 && line.rfind("the ", 0) != 0) return std::nullopt;
  line = line.substr(4);
  EnvObject obj;
  if (const std::size_t nf = line.find(" was not found"); nf != std::string::npos) {
    obj.name = Lower(Trim(line.substr(0, nf)));
    return obj;
  }
  const std::size_t is = line.find(" is ");
  if (is == std::string::npos) return std::nullopt;
  obj.name = Lower(Trim(line.substr(0, is)));
  obj.size.x = NumberBefore(line, " m long").value_or(0.05);
  obj.size.y = NumberBefore(line, " m wide").value_or(0.05);
  obj.size.z = NumberBefore(line, " m high").value_or(0.05);
  const std::size_t left = line.find(" m in the left arm");
  const std::size_t right = line.find(" m in the right arm");
  std::optional<Point> in_right = right != std::string::npos ? TupleBefore(line, right) : std::nullopt;
  if (!in_right && left != std::string::npos) {
    if (auto in_left = TupleBefore(line, left)) {
      in_right = Point{in_left->x, in_left->y + kBaseSeparation, in_left->z};
    }
  }
  if (!in_right) return std::nullopt;
  obj.centre = *in_right;
  obj.found = true;
  return obj;
}

std::vector<PromptExample> ParseExamples(std::string_view text) {
  std::vector<PromptExample> out;
  if (IsNone(std::string(text))) return out;
  PromptExample current;
  bool open = false;
  std::string* json_target = nullptr;  // a Tasks:/Poses: value still being collected
  int depth = 0;
  const auto close = [&] {
    if (open && (!current.instruction.empty() || !current.tasks_json.empty() || !current.poses_json.empty())) {
      out.push_back(current);
    }
    current = PromptExample{};
    open = false;
  };
  const auto depth_of = [](const std::string& s) {
    int d = 0;
    for (char c : s) d += (c == '{' || c == '[') ? 1 : (c == '}' || c == ']') ? -1 : 0;
    return d;
  };
  for (const std::string& raw : Lines(text)) {
    const std::string line = StripMarker(raw);
    if (json_target && depth > 0) {
      *json_target += "\n" + line;
      depth += depth_of(line);
      continue;
    }
    json_target = nullptr;
    const std::string lower = Lower(line);
    const std::size_t colon = line.find(':');
    const std::string key = colon == std::string::npos ? "" : Lower(Trim(line.substr(0, colon)));
    const std::string value = colon == std::string::npos ? "" : Trim(line.substr(colon + 1));
    if (lower.rfind("example", 0) == 0 || lower.rfind("demonstration", 0) == 0) {
      close();
      open = true;
      // "Example 1: Instruction: ..." on one line.
      if (const std::size_t at = lower.find("instruction:"); at != std::string::npos) {
        current.instruction = Trim(line.substr(at + 12));
      }
      continue;
    }
    if (key == "instruction") {
      if (open && !current.instruction.empty()) close();
      open = true;
      current.instruction = value;
    } else if (key == "feedback" || key == "correction" || key == "operator feedback" || key == "operator") {
      if (!IsNone(value)) current.feedback.push_back(value);
      open = true;
    } else if (key == "before" || key == "incorrect" || key == "rejected") {
      current.before_json = value;
      json_target = &current.before_json;
      depth = depth_of(value);
      open = true;
    } else if (key.find("tasks") != std::string::npos || key == "task list" || key == "plan") {
      current.tasks_json = value;
      json_target = &current.tasks_json;
      depth = depth_of(value);
      open = true;
    } else if (key.find("poses") != std::string::npos || key == "pose list") {
      current.poses_json = value;
      json_target = &current.poses_json;
      depth = depth_of(value);
      open = true;
    }
  }
  close();
  return out;
}

PromptView ReadPrompt(const llm::ChatRequest& request) {
  PromptView view;
  bool first_user = true;
  bool poses_answer = false;  // the system prompt asks for a {"poses": ...} answer
  for (const llm::ChatMessage& m : request.messages) {
    if (m.role == llm::Role::kSystem) {
      poses_answer = poses_answer || m.content.find("{\"poses\"") != std::string::npos;
      continue;
    }
    if (m.role != llm::Role::kUser) continue;
    const auto sections = Sections(m.content);
    if (first_user) {
      first_user = false;
      if (sections.count("approved tasks")) view.kind = PromptKind::kGeneratePoses;
      else if (sections.count("demonstrations") || (poses_answer && sections.count("instruction"))) view.kind = PromptKind::kPromptOnly;
      else if (sections.count("instruction")) view.kind = PromptKind::kPlanTasks;
      const auto get = [&](const char* name) {
        const auto it = sections.find(name);
        return it == sections.end() ? std::string() : it->second;
      };
      view.instruction = Trim(get("instruction"));
      view.approved_tasks = get("approved tasks");
      if (!IsNone(get("previous plan"))) view.previous_tasks = get("previous plan");
      for (const std::string& line : Lines(get("environment"))) {
        const std::string t = Trim(line);
        if (t.rfind("Environment", 0) == 0) view.environment_header = t;
        if (auto obj = ParseEnvironmentLine(t)) view.objects.push_back(*obj);
      }
      const std::string feedback = get("operator feedback");
      if (!IsNone(feedback)) {
        for (const std::string& line : Lines(feedback)) {
          const std::string t = StripMarker(line);
          if (!IsNone(t)) view.feedback.push_back(t);
        }
      }
      const std::string examples = view.kind == PromptKind::kPromptOnly ? get("demonstrations") : get("retrieved examples");
      view.examples = ParseExamples(examples);
      const auto content = [](const std::string& section) { return IsNone(section) ? std::string() : Trim(section); };
      view.content_text = content(get("environment")) + "\n" + content(examples) + "\n" + content(feedback) + "\n" + view.instruction;
      continue;
    }
    // A later user turn: a re-ask or a pose fix; its problem lines.
    std::vector<std::string> problems;
    const auto it = sections.find("problems found");
    for (const std::string& line : Lines(it == sections.end() ? m.content : it->second)) {
      const std::string t = StripMarker(line);
      if (!t.empty()) problems.push_back(t);
    }
    view.fix_rounds.push_back(std::move(problems));
  }
  return view;
}

}  // namespace kecra::planner
