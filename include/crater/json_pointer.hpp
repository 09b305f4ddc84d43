// SPDX-License-Identifier: MIT
// `--set POINTER=VALUE` overrides by JSON pointer (RFC 6901), shared by the CLI and the study engine.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace crater {

struct Override {
  std::string pointer;
  nlohmann::json value;
};

// Parses "POINTER=VALUE"; VALUE is read as JSON when it parses (1000, true, "x"), else as a string.
Override parseOverride(const std::string& text);

// Replaces the value at `pointer` in `document`. The pointer must address an existing value of the
// same kind (number for number, string for string, object for object); otherwise InputError
// naming `file` and the pointer.
void applyOverride(nlohmann::json& document, const Override& override_value, const std::string& file);

// Reads the number at `pointer`; InputError when it addresses nothing or a non-number.
double numberAt(const nlohmann::json& document, const std::string& pointer, const std::string& file);

}  // namespace crater
