// Whether text is valid UTF-8: recipe strings end up in JSON (the store's
// key texts and manifests) and SQLite, which accept nothing else.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace ppipe::pipeline {

// The byte offset of the first byte that does not start a well-formed
// UTF-8 sequence (overlong forms, surrogates and code points above
// U+10FFFF count as malformed), or nullopt when the whole text is valid.
std::optional<std::size_t> first_invalid_utf8(const std::string& text);

}  // namespace ppipe::pipeline
