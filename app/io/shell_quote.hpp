// A path or argument as a POSIX shell reads it back: a command printed for the user to paste
// (`fipsph resume DIR`) works for a folder with spaces, quotes or other special characters.
#pragma once

#include <string>
#include <string_view>

namespace fipsph::io {

inline std::string shellQuote(std::string_view word) {
  const bool plain = !word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                             "0123456789_./-+:=,@%") == std::string_view::npos;
  if (plain) return std::string(word);
  std::string q = "'";
  for (const char c : word) {
    if (c == '\'') q += "'\\''";  // end the quote, an escaped quote, quote again
    else q += c;
  }
  return q + "'";
}

}  // namespace fipsph::io
