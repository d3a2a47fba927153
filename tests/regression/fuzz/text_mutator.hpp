// Deterministic mutations of case, study and trace files for the fuzz tests: each call applies
// one to three edits drawn from a seeded generator and says which, for the failure messages.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace shockfrac::test {

struct Mutant {
  std::string text;
  std::string edits; // one line per edit: what was done where
};

/// A YAML file edited: lines deleted or duplicated, keys renamed, values of the wrong type, unit,
/// sign or size, NaN and inf, unicode, broken syntax (brackets, quotes, indentation, truncation).
Mutant mutate_yaml(const std::string& text, std::mt19937_64& rng);

/// A trace CSV edited: numbers, headers, units and lines (deleted, duplicated, swapped, garbled).
Mutant mutate_csv(const std::string& text, std::mt19937_64& rng);

/// The generator of mutation `index` of file `file_index`: the same mutants on every run.
std::mt19937_64 fuzz_rng(std::uint64_t file_index, std::uint64_t index);

/// Mutations per file in `make test`, times SHOCKFRAC_FUZZ_SCALE when set (`make fuzz`).
int fuzz_count(int base);

} // namespace shockfrac::test
