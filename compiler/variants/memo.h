#pragma once
// A thread-safe memo: the first caller of a key computes its value, concurrent callers of the
// same key wait for that result instead of computing it again. Values are returned by copy.

#include <future>
#include <map>
#include <mutex>

namespace jcf::variants {

template <typename Key, typename Value>
class Memo {
 public:
  template <typename Compute>
  Value get(const Key& key, Compute&& compute) {
    std::promise<Value> promise;
    std::shared_future<Value> future;
    bool mine = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto [it, inserted] = entries_.try_emplace(key);
      if (inserted) it->second = promise.get_future().share();
      future = it->second;
      mine = inserted;
    }
    if (mine) {
      try {
        promise.set_value(compute());
      } catch (...) {
        promise.set_exception(std::current_exception());
      }
    }
    return future.get();
  }

 private:
  std::mutex mutex_;
  std::map<Key, std::shared_future<Value>> entries_;
};

}  // namespace jcf::variants
