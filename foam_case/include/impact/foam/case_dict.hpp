/// \file case_dict.hpp
/// \brief The one reader of caseSettings (and of any OpenFOAM dictionary's
///        one-line entries): scalar entries `key value;` and one-line lists
///        `key (a b c);`. compare's reader and the case's scripts (through
///        `case-value`) both read the dictionary with it.
#pragma once

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <istream>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace impact::foam {

/// A dictionary that cannot be read, or an entry that is not what it should be.
struct DictError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The words of one line: split at whitespace, parentheses removed.
inline std::vector<std::string> dict_words(std::string_view line) {
  std::vector<std::string> w(1);
  for (const char c : line) {
    if (c == '(' || c == ')') continue;
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!w.back().empty()) w.emplace_back();
    } else {
      w.back() += c;
    }
  }
  if (w.back().empty()) w.pop_back();
  return w;
}

using DictEntries = std::map<std::string, std::string, std::less<>>;

/// Entries `key value;` of a dictionary's text, the value's words joined by
/// one space (`ddtScheme CrankNicolson 0.9;`; a one-line list's numbers
/// without its parentheses); the first of each key, `//` comments dropped.
inline DictEntries parse_entries(std::istream& in) {
  DictEntries e;
  for (std::string s; std::getline(in, s);) {
    const std::vector<std::string> w = dict_words(s.substr(0, s.find("//")));
    if (w.size() < 2 || w.back().back() != ';') continue;
    std::string v;
    for (std::size_t i = 1; i < w.size(); ++i) v += (i > 1 ? " " : "") + w[i];
    v.pop_back();  // the ';'
    if (!v.empty()) e.emplace(w[0], v);
  }
  return e;
}

/// The words of a one-line list entry `key (a b c);` (the first line whose
/// first word is key), or nothing when there is none.
inline std::optional<std::vector<std::string>> parse_list(std::istream& in, std::string_view key) {
  for (std::string s; std::getline(in, s);) {
    std::vector<std::string> w = dict_words(s.substr(0, s.find("//")));
    if (w.empty() || w[0] != key) continue;
    std::vector<std::string> v;
    for (std::size_t i = 1; i < w.size(); ++i) {
      std::string x = w[i];
      if (!x.empty() && x.back() == ';') x.pop_back();
      if (!x.empty()) v.push_back(x);
    }
    return v;
  }
  return std::nullopt;
}

/// parse_entries of a file.
inline DictEntries read_entries(const std::filesystem::path& f) {
  std::ifstream in(f);
  if (!in) throw DictError(f.string() + ": missing or unreadable");
  return parse_entries(in);
}

/// parse_list of a file.
inline std::optional<std::vector<std::string>> read_list(const std::filesystem::path& f, std::string_view key) {
  std::ifstream in(f);
  if (!in) throw DictError(f.string() + ": missing or unreadable");
  return parse_list(in, key);
}

}  // namespace impact::foam
