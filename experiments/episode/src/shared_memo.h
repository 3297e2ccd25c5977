#pragma once
/// \file shared_memo.h
/// A thread-safe memo shared by the workers of a run (experiments/episode/src/episode_runner.cc keeps plan
/// outcomes and DMP rollouts in it). Private to furrow_experiments.

#include <chrono>
#include <cstdint>
#include <functional>
#include <future>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

namespace furrow::episode {

/// FNV-1a, 64 bits, from `seed`.
inline std::uint64_t fnv1a(const std::string& bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

/// Values by key, each computed once: a 128-bit digest of the key's bytes (two independent 64-bit
/// hashes) -> the value. A thread that finds a value in flight on another thread waits for it.
/// Keeps finished values up to a budget of their `cost`, dropping the least recently used first.
template <class Value>
class SharedMemo {
 public:
  using Key = std::pair<std::uint64_t, std::uint64_t>;
  using Cost = std::function<std::size_t(const Value&)>;

  /// Unbounded without `cost`.
  explicit SharedMemo(std::size_t budget = 0, Cost cost = {}) : budget_(budget), cost_(std::move(cost)) {}

  static Key digest(const std::string& bytes) {
    return {std::hash<std::string>{}(bytes), fnv1a(bytes, 0xcbf29ce484222325ULL)};
  }

  /// The value at `bytes`: stored, or from `compute` (and then stored as `stored(value)`), or,
  /// while another thread computes it, that thread's value once it is done, or nothing at once
  /// when `wait` is false.
  template <class Compute, class Stored>
  std::optional<Value> get(const std::string& bytes, Compute compute, Stored stored, bool wait = true) {
    const Key key = digest(bytes);
    std::unique_lock<std::mutex> lock(mutex_);
    const auto it = entries_.find(key);
    if (it != entries_.end()) {
      recent_.splice(recent_.begin(), recent_, it->second.recent);
      const std::shared_future<Value> f = it->second.value;
      lock.unlock();
      if (!wait && f.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
      return f.get();
    }
    std::promise<Value> promise;
    recent_.push_front(key);
    entries_.emplace(key, Entry{promise.get_future().share(), recent_.begin(), 0});
    lock.unlock();
    try {
      Value v = compute();
      Value kept = stored(v);
      const std::size_t cost = cost_ ? std::max<std::size_t>(1, cost_(kept)) : 0;
      promise.set_value(std::move(kept));
      if (cost > 0) keep(key, cost);
      return v;
    } catch (...) {
      promise.set_exception(std::current_exception());
      throw;
    }
  }

 private:
  struct Entry {
    std::shared_future<Value> value;
    typename std::list<Key>::iterator recent;
    std::size_t cost;  ///< 0: in flight, failed, or not counted
  };

  /// Counts the finished value at `key`, then drops the least recently used over the budget.
  void keep(const Key& key, std::size_t cost) {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.at(key).cost = cost;
    total_ += cost;
    for (auto it = recent_.end(); total_ > budget_ && it != recent_.begin();) {
      const auto e = entries_.find(*--it);
      if (e->second.cost == 0) continue;
      total_ -= e->second.cost;
      entries_.erase(e);
      it = recent_.erase(it);
    }
  }

  const std::size_t budget_;
  const Cost cost_;
  std::mutex mutex_;
  std::map<Key, Entry> entries_;
  std::list<Key> recent_;  ///< most recently used first
  std::size_t total_ = 0;
};

}  // namespace furrow::episode
