#include "kecra/llm/chat_model.hpp"

#include <cmath>
#include <string>

#include "kecra/core/enum_names.hpp"
#include "kecra/core/error.hpp"

namespace kecra::llm {

namespace {

constexpr EnumName<Role> kRoleNames[] = {{Role::kSystem, "system"}, {Role::kUser, "user"}, {Role::kAssistant, "assistant"}};
static_assert(IsCompleteTable(kRoleNames));

}  // namespace

const char* RoleName(Role role) { return NameOf(kRoleNames, role); }

Role ParseRole(std::string_view name) {
  if (const auto role = ValueOf(kRoleNames, name)) return *role;
  throw InputError("unknown chat role '" + std::string(name) + "' (expected " + NameList(kRoleNames) + ")");
}

void to_json(nlohmann::json& j, const ChatMessage& message) {
  j = {{"role", RoleName(message.role)}, {"content", message.content}};
}

void from_json(const nlohmann::json& j, ChatMessage& message) {
  message.role = ParseRole(j.at("role").get<std::string>());
  message.content = j.at("content").get<std::string>();
}

ResponseFormat ResponseFormat::JsonObject() {
  ResponseFormat format;
  format.type = Type::kJsonObject;
  return format;
}

ResponseFormat ResponseFormat::JsonSchema(std::string name, nlohmann::json schema, bool strict) {
  ResponseFormat format;
  format.type = Type::kJsonSchema;
  format.schema_name = std::move(name);
  format.schema = std::move(schema);
  format.strict = strict;
  return format;
}

void ChatRequest::Validate() const {
  if (model.empty()) throw InputError("chat request: no model given");
  if (messages.empty()) throw InputError("chat request for model '" + model + "': no messages");
  if (temperature && !(std::isfinite(*temperature) && *temperature >= 0.0 && *temperature <= 2.0)) {
    throw InputError("chat request: temperature " + std::to_string(*temperature) +
                     " is outside [0, 2]");
  }
  if (top_p && !(std::isfinite(*top_p) && *top_p > 0.0 && *top_p <= 1.0)) {
    throw InputError("chat request: top_p " + std::to_string(*top_p) + " is outside (0, 1]");
  }
  if (max_tokens && *max_tokens <= 0) {
    throw InputError("chat request: max_tokens " + std::to_string(*max_tokens) +
                     " must be positive");
  }
  if (response_format.type == ResponseFormat::Type::kJsonSchema) {
    if (response_format.schema_name.empty()) {
      throw InputError("chat request: a json_schema response format needs a schema name");
    }
    if (!response_format.schema.is_object()) {
      throw InputError("chat request: the json_schema '" + response_format.schema_name +
                       "' is not a JSON object");
    }
  }
}

}  // namespace kecra::llm
