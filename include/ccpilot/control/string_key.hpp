#pragma once
// Hash containers keyed by std::string that look up by std::string_view without
// building a string (C++20 heterogeneous lookup): per-step lookups by SUMO ids.
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

namespace ccpilot::control {

struct StringKeyHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view key) const { return std::hash<std::string_view>{}(key); }
};

using StringSet = std::unordered_set<std::string, StringKeyHash, std::equal_to<>>;
template <typename Value>
using StringMap = std::unordered_map<std::string, Value, StringKeyHash, std::equal_to<>>;

}  // namespace ccpilot::control
