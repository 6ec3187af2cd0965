// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <functional>
#include <ostream>
#include <string>

namespace morphkit {

/// Writes `path` atomically: `write` fills a temporary file in the same folder, which is flushed,
/// closed and renamed onto `path` only if `write` returns normally. On any exception the temporary
/// file is removed, the old `path` (if any) is untouched, and the exception propagates.
/// `path == "-"` writes to stdout directly, and so does an existing device, FIFO or socket
/// (/dev/null, /dev/stdout, a named pipe), which a rename would replace.
/// @throws OutputError if the temporary file cannot be created, written or renamed.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

/// Same for content already in memory (JSON text, PNG bytes, glTF buffers).
void write_bytes_atomically(const std::string& path, const std::string& bytes);

}  // namespace morphkit
