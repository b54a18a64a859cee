// The per-process caches of loading, besides the stage cache (translator.cpp): each can be
// dropped, and clear_translation_cache() drops them all, so that a "cold" load is cold.
#pragma once

#include <cstddef>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

namespace fx {

// A process-wide map from a text key to a value, safe across threads, emptied when an insert
// would take it past `max_entries` entries or `max_bytes` bytes (as each insert counts them).
template <typename Value>
class LoadCache {
 public:
  LoadCache(size_t max_entries, size_t max_bytes)
      : max_entries_(max_entries), max_bytes_(max_bytes) {}

  std::optional<Value> find(const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(key);
    if (it == entries_.end()) return std::nullopt;
    return it->second;
  }
  void insert(std::string key, Value value, size_t bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.size() >= max_entries_ || bytes > max_bytes_ - bytes_) clear_locked();
    if (bytes <= max_bytes_ && entries_.emplace(std::move(key), std::move(value)).second)
      bytes_ += bytes;
  }
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    clear_locked();
  }

  static constexpr size_t kUnbounded = std::numeric_limits<size_t>::max();

 private:
  void clear_locked() {
    entries_.clear();
    bytes_ = 0;
  }

  const size_t max_entries_, max_bytes_;
  std::mutex mutex_;
  std::unordered_map<std::string, Value> entries_;
  size_t bytes_ = 0;
};

// Parses of the HLSL generated for asm blocks (asm_shader.cpp).
void clear_generated_parse_cache();
// Compiled effects and shaders decompiled to effect source (bytecode/binary.cpp).
void clear_decompile_cache();

}  // namespace fx
