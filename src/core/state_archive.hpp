// A checkpoint's content in memory (physics.md 6.6): named arrays that every evolving part of a
// run saves and restores bit for bit. io/checkpoint_file writes it as HDF5; the physics modules
// only fill and read it (they never touch a file).
#pragma once

#include "core/error.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace shockfrac::core {

/// FNV-1a 64-bit digest of bytes, continued from `h` (the checkpoint's checksum).
inline std::uint64_t fnv1a_64(std::span<const std::uint8_t> bytes,
                              std::uint64_t h = 14695981039346656037ull) {
  for (const std::uint8_t c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

class StateArchive {
public:
  /// An entry's bytes; `real`: they are doubles (written as such, readable by any HDF5 tool).
  struct Entry {
    std::vector<std::uint8_t> bytes;
    bool real = false;
  };

  /// Any trivially copyable elements (structs are stored as their bytes: the same build and
  /// machine read them back).
  template <class T>
  void put(const std::string& name, std::span<const T> values) {
    static_assert(std::is_trivially_copyable_v<T>);
    Entry& e = entries_[name];
    e.bytes.resize(values.size_bytes());
    if (!values.empty()) std::memcpy(e.bytes.data(), values.data(), values.size_bytes());
    e.real = std::is_same_v<T, double>;
  }
  template <class T, class A>
  void put(const std::string& name, const std::vector<T, A>& values) {
    put(name, std::span<const T>(values.data(), values.size()));
  }
  template <class T>
  void put_value(const std::string& name, const T& value) {
    put(name, std::span<const T>(&value, 1));
  }
  void put_text(const std::string& name, const std::string& text) {
    put(name, std::span<const char>(text.data(), text.size()));
  }
  template <class T>
  void put_optional(const std::string& name, const std::optional<T>& value) {
    put_value<std::uint8_t>(name + ".present", value.has_value());
    if (value) put_value(name, *value);
  }
  void put_entry(const std::string& name, Entry entry) { entries_[name] = std::move(entry); }
  /// Removes every entry whose name starts with `prefix`.
  void erase_prefix(const std::string& prefix) {
    for (auto it = entries_.lower_bound(prefix);
         it != entries_.end() && it->first.compare(0, prefix.size(), prefix) == 0;)
      it = entries_.erase(it);
  }

  /// Replaces `out` with the entry's elements. InputError when it is missing or of another size.
  template <class T, class A>
  void get(const std::string& name, std::vector<T, A>& out) const {
    static_assert(std::is_trivially_copyable_v<T>);
    const Entry& e = entry(name);
    if (e.bytes.size() % sizeof(T) != 0)
      throw InputError("checkpoint entry '" + name + "' has " + std::to_string(e.bytes.size()) +
                       " bytes, not a whole number of elements of " + std::to_string(sizeof(T)));
    out.resize(e.bytes.size() / sizeof(T));
    if (!out.empty()) std::memcpy(out.data(), e.bytes.data(), e.bytes.size());
  }
  template <class T>
  T value(const std::string& name) const {
    std::vector<T> v;
    get(name, v);
    if (v.size() != 1)
      throw InputError("checkpoint entry '" + name + "' holds " + std::to_string(v.size()) +
                       " values, expected one");
    return v[0];
  }
  template <class T>
  void get_value(const std::string& name, T& out) const {
    out = value<T>(name);
  }
  std::string text(const std::string& name) const {
    const Entry& e = entry(name);
    return std::string(e.bytes.begin(), e.bytes.end());
  }
  template <class T>
  void get_optional(const std::string& name, std::optional<T>& out) const {
    out.reset();
    if (value<std::uint8_t>(name + ".present")) out = value<T>(name);
  }

  bool contains(const std::string& name) const { return entries_.count(name) > 0; }
  const Entry& entry(const std::string& name) const {
    const auto it = entries_.find(name);
    if (it == entries_.end())
      throw InputError("checkpoint entry '" + name + "' is missing (written by another version?)");
    return it->second;
  }
  const std::map<std::string, Entry>& entries() const { return entries_; }

  /// FNV-1a over every entry's name, size and bytes in name order (the manifest's checksum).
  std::uint64_t digest() const {
    std::uint64_t h = 14695981039346656037ull;
    for (const auto& [name, e] : entries_) {
      h = fnv1a_64({reinterpret_cast<const std::uint8_t*>(name.data()), name.size()}, h);
      const std::uint64_t n = e.bytes.size();
      h = fnv1a_64({reinterpret_cast<const std::uint8_t*>(&n), sizeof n}, h);
      h = fnv1a_64(e.bytes, h);
    }
    return h;
  }

  /// The archive as one byte string (a message between ranks: the same build reads it back), and
  /// back; InputError for a truncated string.
  std::vector<std::uint8_t> to_bytes() const {
    std::vector<std::uint8_t> out;
    const auto append = [&](const void* data, std::size_t n) {
      const auto* b = static_cast<const std::uint8_t*>(data);
      out.insert(out.end(), b, b + n);
    };
    for (const auto& [name, e] : entries_) {
      const std::uint64_t sizes[] = {name.size(), e.bytes.size(), e.real ? 1u : 0u};
      append(sizes, sizeof sizes);
      append(name.data(), name.size());
      append(e.bytes.data(), e.bytes.size());
    }
    return out;
  }
  static StateArchive from_bytes(std::span<const std::uint8_t> bytes) {
    StateArchive a;
    std::size_t at = 0;
    const auto take = [&](std::size_t n) {
      if (n > bytes.size() - at) throw InputError("state archive: the byte string is truncated");
      const std::uint8_t* b = bytes.data() + at;
      at += n;
      return b;
    };
    while (at < bytes.size()) {
      std::uint64_t sizes[3];
      std::memcpy(sizes, take(sizeof sizes), sizeof sizes);
      const auto* name = reinterpret_cast<const char*>(take(sizes[0]));
      const std::uint8_t* data = take(sizes[1]);
      a.put_entry(std::string(name, sizes[0]), {{data, data + sizes[1]}, sizes[2] != 0});
    }
    return a;
  }

private:
  std::map<std::string, Entry> entries_;
};

/// One list of a state's parts for both directions: a class lists its parts once, in a
/// `visit_state(io, self)` template, as `io.field(name, part)`; StateSaver puts each part into the
/// archive, StateLoader gets it back, so no part can be saved and then forgotten on restore.
class StateSaver {
public:
  static constexpr bool loading = false;
  StateSaver(StateArchive& archive, std::string prefix)
      : archive_(archive), prefix_(std::move(prefix) + ".") {}
  template <class T, class A>
  void field(const std::string& name, const std::vector<T, A>& values) {
    archive_.put(prefix_ + name, values);
  }
  template <class T>
  void field(const std::string& name, const std::optional<T>& value) {
    archive_.put_optional(prefix_ + name, value);
  }
  void field(const std::string& name, const std::string& text) {
    archive_.put_text(prefix_ + name, text);
  }
  void field(const std::string& name, const bool& flag) { // as a byte (no vector<bool>)
    archive_.put_value<std::uint8_t>(prefix_ + name, flag);
  }
  template <class T, class A, std::size_t N> // a fixed set of arrays (the fluid's fields)
  void field(const std::string& name, const std::array<std::vector<T, A>, N>& arrays) {
    for (std::size_t i = 0; i < N; ++i) field(name + "." + std::to_string(i), arrays[i]);
  }
  template <class T, class A, class B> // per-thread arrays: their count, then each
  void field(const std::string& name, const std::vector<std::vector<T, A>, B>& rows) {
    field(name + ".count", std::uint64_t(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) field(name + "." + std::to_string(i), rows[i]);
  }
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void field(const std::string& name, const T& value) { archive_.put_value(prefix_ + name, value); }
  /// A part with its own visit_state (a member object), under `name`.
  StateSaver nested(const std::string& name) const { return {archive_, prefix_ + name}; }

private:
  StateArchive& archive_;
  std::string prefix_;
};

class StateLoader {
public:
  static constexpr bool loading = true;
  StateLoader(const StateArchive& archive, std::string prefix)
      : archive_(archive), prefix_(std::move(prefix) + ".") {}
  template <class T, class A>
  void field(const std::string& name, std::vector<T, A>& values) const {
    archive_.get(prefix_ + name, values);
  }
  template <class T>
  void field(const std::string& name, std::optional<T>& value) const {
    archive_.get_optional(prefix_ + name, value);
  }
  void field(const std::string& name, std::string& text) const {
    text = archive_.text(prefix_ + name);
  }
  void field(const std::string& name, bool& flag) const {
    flag = archive_.value<std::uint8_t>(prefix_ + name) != 0;
  }
  template <class T, class A, std::size_t N>
  void field(const std::string& name, std::array<std::vector<T, A>, N>& arrays) const {
    for (std::size_t i = 0; i < N; ++i) field(name + "." + std::to_string(i), arrays[i]);
  }
  template <class T, class A, class B>
  void field(const std::string& name, std::vector<std::vector<T, A>, B>& rows) const {
    std::uint64_t count = 0;
    field(name + ".count", count);
    rows.resize(count);
    for (std::size_t i = 0; i < rows.size(); ++i) field(name + "." + std::to_string(i), rows[i]);
  }
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void field(const std::string& name, T& value) const { archive_.get_value(prefix_ + name, value); }
  StateLoader nested(const std::string& name) const { return {archive_, prefix_ + name}; }

private:
  const StateArchive& archive_;
  std::string prefix_;
};

} // namespace shockfrac::core
