// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A numbered sequence of output files (frame_0000.png, ...) that appears all at once or not at
/// all.
#include <string>
#include <vector>

namespace morphkit {

/// Writes `count` files named by a printf-style `pattern` with one frame number conversion,
/// `%d` or `%0Nd` (N = 1..9; `%%` is a literal %), e.g. "out/frame_%04d.png". Frame i goes first to
/// a hidden temporary file in the target folder; commit() renames every one into place once all
/// were written, so a failed run (an exception, an unwritten frame) leaves no file that looks like
/// part of a finished sequence: the destructor removes every temporary file not committed.
/// Frames already in the folder from an earlier run are not removed. A missing folder is created.
/// write() may be called concurrently for distinct frames.
class FrameSequenceWriter {
public:
  /// A pattern without a frame number is accepted only for count == 1.
  /// @throws OutputError for a bad pattern, count < 1, or a folder that cannot be created.
  FrameSequenceWriter(std::string pattern, int count);
  ~FrameSequenceWriter();
  FrameSequenceWriter(const FrameSequenceWriter&) = delete;
  FrameSequenceWriter& operator=(const FrameSequenceWriter&) = delete;

  /// The final name of frame i (0-based).
  std::string path(int i) const;
  /// Writes frame i's bytes to its temporary file. @throws OutputError if that fails.
  void write(int i, const std::string& bytes);
  /// Renames all frames into place. @throws OutputError if a frame was not written or a rename
  ///   fails (frames renamed before the failure are removed again).
  void commit();

private:
  std::string prefix_, suffix_;
  int digits_ = 0;                 // 0: %d; -1: no frame number
  std::vector<std::string> temp_;  // "" until written
  bool committed_ = false;
};

}  // namespace morphkit
