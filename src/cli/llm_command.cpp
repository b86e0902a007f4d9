// `kecra llm`: talk to a chat model, embed texts, inspect the record/replay cache.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "kecra/core/error.hpp"
#include "kecra/llm/offline_embedder.hpp"
#include "kecra/llm/openai_client.hpp"
#include "kecra/llm/response_cache.hpp"

namespace kecra::cli {
namespace {

// Options shared by `llm chat` and `llm embed`.
struct BackendOptions {
  std::string backend;
  std::string base_url;  // empty: OPENAI_BASE_URL or OpenAI's API
  double timeout_s = 120.0;
  int max_attempts = 4;
  std::string cache_path;
  std::string cache_mode;  // empty: read-write with --cache, off without

  void Register(CLI::App* cmd) {
    cmd->add_option("--base-url", base_url,
                    "OpenAI-compatible server, e.g. http://127.0.0.1:8000/v1 (default: "
                    "$OPENAI_BASE_URL, else https://api.openai.com/v1); the key is read from "
                    "$OPENAI_API_KEY");
    cmd->add_option("--timeout", timeout_s, "Total timeout per HTTP attempt, s")->capture_default_str();
    cmd->add_option("--attempts", max_attempts, "HTTP attempts in all (retries on 408/409/429/5xx)")
        ->capture_default_str();
    cmd->add_option("--cache", cache_path, "SQLite record/replay cache file");
    cmd->add_option("--cache-mode", cache_mode,
                    "off, read-write or replay (default: read-write with --cache, else off)");
  }

  llm::OpenAiConfig OpenAi() const {
    llm::OpenAiConfig config = llm::OpenAiConfig::FromEnvironment();
    if (!base_url.empty()) config.base_url = base_url;
    if (!(timeout_s > 0)) {
      throw InputError("--timeout " + std::to_string(timeout_s) + " must be positive, s");
    }
    config.total_timeout = std::chrono::milliseconds(static_cast<std::int64_t>(timeout_s * 1000.0));
    config.connect_timeout = std::min(config.connect_timeout, config.total_timeout);
    config.retry.max_attempts = max_attempts;
    config.Validate();
    return config;
  }

  llm::CacheMode Mode() const {
    if (cache_mode.empty()) return cache_path.empty() ? llm::CacheMode::kOff : llm::CacheMode::kReadWrite;
    const llm::CacheMode mode = llm::ParseCacheMode(cache_mode);
    if (mode != llm::CacheMode::kOff && cache_path.empty()) {
      throw InputError("--cache-mode " + cache_mode + " needs --cache PATH");
    }
    return mode;
  }

  // The cache file, or null when the mode is off.
  std::unique_ptr<llm::ResponseCache> OpenCache(llm::CacheMode mode) const {
    if (mode == llm::CacheMode::kOff) return nullptr;
    if (mode == llm::CacheMode::kReplay && !std::filesystem::exists(cache_path)) {
      throw InputError("replay mode: no cache file at " + cache_path);
    }
    return llm::ResponseCache::Open(cache_path);
  }
};

class LlmCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* llm = app.add_subcommand("llm", "Chat with a model, embed texts, manage the LLM cache");
    llm->require_subcommand(1);

    chat_ = llm->add_subcommand("chat", "Send one user message to a chat model and print the answer");
    chat_options_.backend = "openai";
    chat_->add_option("--backend", chat_options_.backend, "Chat backend: openai")->capture_default_str();
    chat_->add_option("--model,-m", model_, "Model name")->capture_default_str();
    chat_->add_option("--system", system_, "System message sent before the text");
    chat_->add_option("--temperature", temperature_, "Sampling temperature, 0..2");
    chat_->add_option("--top-p", top_p_, "Nucleus sampling mass, (0, 1]");
    chat_->add_option("--seed", seed_, "Sampling seed (servers that support it)");
    chat_->add_option("--max-tokens", max_tokens_, "Upper bound on generated tokens");
    chat_->add_flag("--json", json_object_, "Ask for a JSON object (response_format json_object)");
    chat_->add_flag("--usage", show_usage_, "Also print model, tokens, latency and cache use");
    chat_->add_option("text", text_, "The user message")->required();
    chat_options_.Register(chat_);

    embed_ = llm->add_subcommand("embed", "Embed texts and print their cosine similarities");
    embed_options_.backend = "offline";
    embed_->add_option("--backend", embed_options_.backend, "Embedding backend: offline or openai")
        ->capture_default_str();
    embed_->add_option("--model,-m", embedding_model_, "Embedding model (openai backend)")
        ->capture_default_str();
    embed_->add_option("--dimensions", dimensions_, "Vector length (offline: default 512; openai: "
                                                    "text-embedding-3 models only)");
    embed_->add_flag("--vectors", print_vectors_, "Also print each vector as a JSON array");
    embed_->add_option("texts", texts_, "Texts to embed")->required();
    embed_options_.Register(embed_);

    CLI::App* cache = llm->add_subcommand("cache", "Inspect or empty a record/replay cache file");
    cache->require_subcommand(1);
    stats_ = cache->add_subcommand("stats", "Print the number and size of the stored answers");
    export_ = cache->add_subcommand("export", "Write every entry as one JSON line");
    clear_ = cache->add_subcommand("clear", "Delete every entry");
    for (CLI::App* node : {stats_, export_, clear_}) {
      node->add_option("--cache", cache_path_, "SQLite cache file")->required();
    }
    export_->add_option("--out,-o", out_, "File to write (default: standard output)");
    merge_ = cache->add_subcommand("merge", "Add the entries of cache files (one per shard, say) to one cache; a key present keeps its answer");
    merge_->add_option("inputs", merge_inputs_, "Cache files to read")->required();
    merge_->add_option("--out,-o", out_, "The cache to add them to (created if needed)")->required();
    return llm;
  }

  int Run() override {
    if (chat_->parsed()) return RunChat();
    if (embed_->parsed()) return RunEmbed();
    return RunCache();
  }

 private:
  int RunChat() {
    if (chat_options_.backend != "openai") {
      throw InputError("unknown chat backend '" + chat_options_.backend + "' (available: openai)");
    }
    const llm::CacheMode mode = chat_options_.Mode();
    llm::OpenAiConfig config = chat_options_.OpenAi();
    if (mode != llm::CacheMode::kReplay) config.RequireKey();
    std::unique_ptr<llm::ResponseCache> cache = chat_options_.OpenCache(mode);
    std::unique_ptr<llm::ChatModel> backend;
    if (mode != llm::CacheMode::kReplay) backend = std::make_unique<llm::OpenAiChatModel>(config);
    llm::CachingChatModel model(std::move(backend), cache.get(), mode);

    llm::ChatRequest request;
    request.model = model_;
    if (!system_.empty()) request.messages.push_back({llm::Role::kSystem, system_});
    request.messages.push_back({llm::Role::kUser, text_});
    request.temperature = temperature_;
    request.top_p = top_p_;
    request.seed = seed_;
    request.max_tokens = max_tokens_;
    if (json_object_) request.response_format = llm::ResponseFormat::JsonObject();
    const llm::ChatResponse response = model.Complete(request);
    std::cout << response.text << "\n";
    if (show_usage_) {
      std::cout << "[" << response.model << ", finish " << response.finish_reason << ", "
                << response.usage.prompt_tokens << " prompt + " << response.usage.completion_tokens
                << " completion tokens, " << std::fixed << std::setprecision(3) << response.latency_s
                << " s" << (response.from_cache ? ", from cache" : "") << "]\n";
    }
    return 0;
  }

  int RunEmbed() {
    const llm::CacheMode mode = embed_options_.Mode();
    std::unique_ptr<llm::Embedder> backend;
    if (embed_options_.backend == "offline") {
      llm::OfflineEmbedderOptions options;
      if (dimensions_) options.dimension = *dimensions_;
      backend = std::make_unique<llm::OfflineEmbedder>(options);
    } else if (embed_options_.backend == "openai") {
      llm::OpenAiConfig config = embed_options_.OpenAi();
      if (mode != llm::CacheMode::kReplay) config.RequireKey();
      config.embedding_model = embedding_model_;
      config.embedding_dimensions = dimensions_;
      backend = std::make_unique<llm::OpenAiEmbedder>(config);
    } else {
      throw InputError("unknown embedding backend '" + embed_options_.backend +
                       "' (available: offline, openai)");
    }
    std::unique_ptr<llm::ResponseCache> cache = embed_options_.OpenCache(mode);
    llm::CachingEmbedder embedder(std::move(backend), cache.get(), mode);
    const llm::Embeddings result = embedder.Embed(texts_);
    if (print_vectors_) {
      for (const std::vector<float>& vector : result.vectors) std::cout << nlohmann::json(vector).dump() << "\n";
    }
    std::cout << std::fixed << std::setprecision(4);
    if (texts_.size() == 2) {
      std::cout << "cosine similarity: " << llm::CosineSimilarity(result.vectors[0], result.vectors[1])
                << "\n";
    } else if (texts_.size() > 2) {
      for (std::size_t i = 0; i < texts_.size(); ++i) {
        for (std::size_t j = i + 1; j < texts_.size(); ++j) {
          std::cout << "cosine similarity " << i + 1 << "~" << j + 1 << ": "
                    << llm::CosineSimilarity(result.vectors[i], result.vectors[j]) << "\n";
        }
      }
    }
    std::cout << "model " << embedder.ModelId() << ", " << result.vectors.front().size()
              << " dimensions" << (result.from_cache ? ", from cache" : "") << "\n";
    return 0;
  }

  int RunCache() {
    if (merge_->parsed()) {
      const llm::CacheMergeSummary s =
          llm::MergeCaches(std::vector<std::filesystem::path>(merge_inputs_.begin(), merge_inputs_.end()), out_);
      std::cout << "merged " << merge_inputs_.size() << " cache files into " << out_ << ": " << s.read << " entries read, " << s.added
                << " added, " << s.read - s.added << " already there";
      if (s.differing) std::cout << " (" << s.differing << " of them with another answer: the one there is kept)";
      std::cout << "\n";
      return 0;
    }
    if (!std::filesystem::exists(cache_path_)) {
      throw InputError("no LLM cache file at " + cache_path_);
    }
    std::unique_ptr<llm::ResponseCache> cache = llm::ResponseCache::Open(cache_path_);
    if (stats_->parsed()) {
      const llm::CacheStats stats = cache->Stats();
      std::cout << cache_path_ << ": " << stats.entries << " entries (" << stats.chat_entries
                << " chat, " << stats.embedding_entries << " embeddings), " << stats.stored_bytes
                << " bytes of requests and answers\n";
      return 0;
    }
    if (export_->parsed()) {
      std::ofstream file;
      if (!out_.empty()) {
        file.open(out_);
        if (!file) throw InputError("cannot write " + out_);
      }
      std::ostream& out = out_.empty() ? std::cout : file;
      std::int64_t count = 0;
      cache->ForEach([&out, &count](const llm::CacheEntry& entry) {
        const nlohmann::json line = {
            {"key", entry.key},
            {"endpoint", entry.endpoint},
            {"model", entry.model},
            {"created_at", entry.created_at},
            {"request", nlohmann::json::parse(entry.request, nullptr, false)},
            {"response", nlohmann::json::parse(entry.response, nullptr, false)}};
        out << line.dump() << "\n";
        ++count;
      });
      if (!out_.empty()) std::cout << "wrote " << count << " entries to " << out_ << "\n";
      return 0;
    }
    const std::int64_t removed = cache->Clear();
    std::cout << "removed " << removed << " entries from " << cache_path_ << "\n";
    return 0;
  }

  CLI::App* chat_ = nullptr;
  CLI::App* embed_ = nullptr;
  CLI::App* stats_ = nullptr;
  CLI::App* export_ = nullptr;
  CLI::App* clear_ = nullptr;
  CLI::App* merge_ = nullptr;
  std::vector<std::string> merge_inputs_;

  BackendOptions chat_options_;
  std::string model_ = "gpt-4o";
  std::string system_;
  std::optional<double> temperature_;
  std::optional<double> top_p_;
  std::optional<std::int64_t> seed_;
  std::optional<int> max_tokens_;
  bool json_object_ = false;
  bool show_usage_ = false;
  std::string text_;

  BackendOptions embed_options_;
  std::string embedding_model_ = "text-embedding-3-small";
  std::optional<int> dimensions_;
  bool print_vectors_ = false;
  std::vector<std::string> texts_;

  std::string cache_path_;
  std::string out_;
};

}  // namespace

std::unique_ptr<Command> MakeLlmCommand() { return std::make_unique<LlmCommand>(); }

}  // namespace kecra::cli
