// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/mocap_clip.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <vector>

#include "formats/asf_amc.h"
#include "formats/format_error.h"
#include "formats/v3d.h"

namespace morphkit {
namespace {

std::string lower_extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// The one .asf file in the folder of `amc`.
std::string asf_beside(const std::string& amc) {
  std::vector<std::string> found;
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::path(amc).parent_path();
  for (const auto& e : std::filesystem::directory_iterator(dir.empty() ? "." : dir, ec)) {
    if (lower_extension(e.path().string()) == ".asf") found.push_back(e.path().string());
  }
  if (found.size() != 1) {
    throw FormatError(amc, found.empty() ? "no .asf skeleton beside the .amc (hint: give one)"
                                         : "several .asf skeletons beside the .amc (hint: "
                                           "choose one)");
  }
  return found[0];
}

}  // namespace

SkeletonSequence read_mocap_clip(const std::string& path, const MocapClipOptions& o) {
  const std::string ext = lower_extension(path);
  if (ext == ".bvh") return read_bvh_skeletons(path, o);
  if (!o.joint_map.empty() && (ext == ".amc" || ext == ".v3d")) {
    throw FormatError(path, "a joint map applies to BVH clips only");
  }
  const MocapPlacement& placement = o;
  if (ext == ".amc") {
    AsfAmcOptions a;
    static_cast<MocapPlacement&>(a) = placement;
    a.scale = o.scale;
    if (o.source_rate > 0) a.source_rate = o.source_rate;
    return read_asf_amc_skeletons(o.asf.empty() ? asf_beside(path) : o.asf, path, a);
  }
  if (ext == ".v3d") {
    V3dOptions v;
    static_cast<MocapPlacement&>(v) = placement;
    if (o.scale > 0) v.scale = o.scale;
    if (o.source_rate > 0) v.source_rate = o.source_rate;
    return read_v3d_skeletons(path, v);
  }
  throw FormatError(path, "unknown mocap clip extension '" + ext + "' (known: .bvh, .amc, .v3d)");
}

}  // namespace morphkit
