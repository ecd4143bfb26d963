#pragma once
// Case files: YAML or JSON text → sph.v1.CaseSpec (protobuf's JSON mapping) → validated →
// the engine's SimulationConfig. Every rejection names the field's path, the value and why,
// before anything runs. Used by sphctl's local run and by sphd.
#include <cstddef>
#include <map>
#include <utility>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/model/config.hpp"
#include "sph/v1/case.pb.h"

namespace sph::caselib {

// What one case file or one override may hold. A hostile or mistaken input (a file of aliases
// that expands a billion times, a path of a million steps, a 300-million-element index) is
// refused by these before it costs sphd or sphctl more than a few hundred MB or its stack.
inline constexpr std::size_t kMaxCaseBytes = 8u << 20;         // text of a case file
inline constexpr std::size_t kMaxCaseNodes = 1'000'000;        // values once aliases are expanded
inline constexpr int kMaxCaseDepth = 64;                       // nesting of maps and lists
inline constexpr std::size_t kMaxPathLength = 256;             // an override's path, characters
inline constexpr std::size_t kMaxPathSteps = 16;               // its names and indices
inline constexpr std::size_t kMaxOverrideBytes = 64u << 10;    // an override's value
// An error repeats at most this much of a value or a path (then "... (N bytes)"), so that a
// huge value cannot make the reply itself too large to send.
inline constexpr std::size_t kMaxEchoedChars = 120;
// `s` cut to `limit` bytes (at a UTF-8 boundary) with "... (N bytes)" after it, or `s` itself.
std::string clamp_echo(std::string s, std::size_t limit);

struct FieldError {
  std::string path;    // e.g. "fluid_blocks[0].box.max.y"
  std::string value;   // as written, or "" when missing
  std::string reason;
  int line = 0, column = 0;  // in the case file, from 1; 0: not from a file, or not found there
  std::string to_string() const;
};

// Where each field of a case file is written: path → (line, column), from 1.
using CaseLocations = std::map<std::string, std::pair<int, int>>;

// Gives each error without a place the place of its field in the file, or of the nearest
// enclosing field that is written there (a missing field: the message that lacks it).
void locate(std::vector<FieldError>& errors, const CaseLocations& where);

// Thrown for any bad case: parse errors and validation errors alike.
class CaseError : public std::invalid_argument {
 public:
  explicit CaseError(std::vector<FieldError> errors);
  const std::vector<FieldError>& errors() const { return errors_; }

 private:
  std::vector<FieldError> errors_;
};

// Parses YAML or JSON text (JSON is YAML too; both go through protobuf's JSON parser). Every
// unknown field (with the nearest known name), bad enum name (with the choices) and wrong kind
// of value is reported at once, each with its line and column. `where`: the place of every field.
// A name a case file may still use but should no longer write: an enum value by its wire name
// (KERNEL_WENDLAND_C2) or by a name an older release used (SHIFTING_FULL, X_MIN), where the
// case format now writes `wendland_c2`, `full`, `x_min`. `at` is the field, the name as written
// and its place; `write` what to write there instead. sphctl prints each; `sphctl upgrade`
// rewrites the file with them.
struct CaseWarning {
  FieldError at;
  std::string write;
  std::string to_string() const;
};
using CaseWarnings = std::vector<CaseWarning>;

// The version of the case format this build writes (CaseSpec.case_format) and reads up to.
inline constexpr int kCaseFormat = 2;

v1::CaseSpec parse_case(const std::string& text, CaseLocations* where = nullptr, CaseWarnings* warnings = nullptr);
v1::CaseSpec load_case_file(const std::string& path, CaseLocations* where = nullptr, CaseWarnings* warnings = nullptr);

// The text of a case file with each warning's replacement written in place of the old name,
// everything else (comments, layout) as it was, and `case_format` set to kCaseFormat.
std::string upgraded_case_text(const std::string& text, const CaseWarnings& warnings);

// Sets one field by its path (proto or JSON names, dots between levels, [i] for list items) to a
// YAML/JSON value, e.g. set_field(c, "particle_spacing", "0.02"). Throws CaseError.
void set_field(v1::CaseSpec& c, const std::string& path, const std::string& value);

// All problems of a case, empty when it can run.
std::vector<FieldError> validate(const v1::CaseSpec& c);

// Validates, then translates. Throws CaseError.
SimulationConfig to_config(const v1::CaseSpec& c);

std::string to_json(const v1::CaseSpec& c);

}  // namespace sph::caselib
