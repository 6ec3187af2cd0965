// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/read_gp_model_file.h"

#include <fstream>
#include <iostream>

#include "formats/binary_gp_model.h"
#include "formats/json_gp_model.h"

namespace morphkit {

PostureModel read_gp_model_file(const std::string& path) {
  constexpr int kBinaryFirstByte = static_cast<unsigned char>(kGpModelBinaryMagic[0]);
  int first = std::char_traits<char>::eof();
  if (path == "-") {
    first = std::cin.peek();  // peeking consumes nothing: the reader chosen sees every byte
  } else {
    std::ifstream in(path, std::ios::binary);
    if (in) first = in.get();  // a file that cannot be opened: the JSON reader says why
  }
  return first == kBinaryFirstByte ? read_gp_model_binary(path) : read_gp_model_json(path);
}

}  // namespace morphkit
