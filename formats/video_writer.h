// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A morph as one video file: GIF by morphkit itself, other containers through ffmpeg.
#include <string>
#include <vector>

#include "core/render/rgba_image.h"

namespace morphkit {

/// Writes `frames` (all the same size) atomically as a video at `fps` frames per second, over the
/// opaque `background` where they are transparent. The container is chosen by the extension:
/// - `.gif`: encode_gif() (delay 100 / fps hundredths of a second, rounded, at least 1);
/// - `.mp4`, `.mkv`, `.avi`, `.mov`, `.webm`: the `ffmpeg` program on PATH, fed raw RGBA frames
///   (H.264 yuv420p for .mp4/.mkv/.mov, MJPEG for .avi, VP9 for .webm; odd sizes padded by one
///   pixel). OpenCV's videoio is not used: Debian's libopencv-videoio pulls in the whole ffmpeg
///   stack anyway.
/// @throws OutputError for another extension, when ffmpeg is needed but not installed ("no
///   video encoder"), when ffmpeg fails, or when the file cannot be written.
/// @throws InvalidInput for no frame, frames of different sizes, or fps outside 1..120.
void write_video(const std::string& path, const std::vector<RgbaImage>& frames, double fps,
                 Rgba8 background = {255, 255, 255, 255});

/// Checks before any work that write_video() can write `path`'s container on this machine.
/// @throws OutputError as write_video() would for the extension or a missing ffmpeg.
void check_video_container(const std::string& path);

}  // namespace morphkit
