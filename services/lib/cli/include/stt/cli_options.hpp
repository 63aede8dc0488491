// Command-line declarations the tools share (CLI11).
#pragma once

#include <CLI/CLI.hpp>

namespace stt::cli {

// An option whose value `check` validates and whose default --help shows.
template <typename T>
void AddChecked(CLI::App& app, const char* name, T& value, const char* description,
                const CLI::Validator& check) {
  app.add_option(name, value, description)->check(check)->capture_default_str();
}

}  // namespace stt::cli
