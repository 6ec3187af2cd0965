// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/skeleton_csv_stream.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string_view>
#include <vector>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/format_number.h"
#include "formats/input_name.h"

namespace morphkit {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

constexpr int kAxisCount = 5;  // x, y, z, state, reliability
const char* const kAxes[kAxisCount] = {"x", "y", "z", "state", "reliability"};

struct Column {
  int joint = -1;
  int axis = -1;
};

}  // namespace

struct SkeletonCsvReader::Impl {
  std::string name;
  std::ifstream file;
  std::istream* in = nullptr;
  bool allow_nan = false;
  long line = 0;
  long rows = 0;
  std::vector<std::string> header;
  std::vector<Column> columns;
  bool states = false, reliability = false;
  bool has_previous_time = false;
  double previous_time = 0;
  std::string text;

  [[noreturn]] void fail(const std::string& problem) const {
    throw FormatError(name, "line " + std::to_string(line) + ": " + problem);
  }

  // The next line (empty lines are allowed only at the end), at most kMaxSkeletonCsvLineBytes:
  // read through the stream buffer so that an endless line is refused before it is held.
  bool read_line() {
    text.clear();
    std::streambuf* buf = in->rdbuf();
    int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) return false;
    ++line;
    for (; c != std::char_traits<char>::eof() && c != '\n'; c = buf->sbumpc()) {
      if (text.size() >= kMaxSkeletonCsvLineBytes) {
        fail("longer than " + std::to_string(kMaxSkeletonCsvLineBytes) + " bytes");
      }
      text.push_back(static_cast<char>(c));
    }
    if (!text.empty() && text.back() == '\r') text.pop_back();
    return true;
  }
};

SkeletonCsvReader::SkeletonCsvReader(const std::string& path, bool allow_nan)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.name = input_name(path);
  m.allow_nan = allow_nan;
  if (path == "-") {
    m.in = &std::cin;
  } else {
    m.file.open(path, std::ios::binary);
    if (!m.file) throw FormatError(m.name, "cannot open file");
    m.in = &m.file;
  }
  if (!m.read_line()) throw FormatError(m.name, "empty file (expected a header line)");
  const std::vector<std::string_view> header = split(m.text);
  if (header.size() < 2 || header[0] != "frame" || header[1] != "time") {
    m.fail("the header must start with 'frame,time'");
  }
  m.columns.resize(header.size());
  int seen[kJointCount][kAxisCount] = {};
  for (std::size_t c = 0; c < header.size(); ++c) m.header.emplace_back(header[c]);
  for (std::size_t c = 2; c < header.size(); ++c) {
    const std::string& col = m.header[c];
    const std::string where = "column " + std::to_string(c + 1) + " ('" + col + "'): ";
    const std::size_t us = col.rfind('_');
    int axis = -1;
    for (int a = 0; a < kAxisCount && us != std::string::npos; ++a) {
      if (col.compare(us + 1, std::string::npos, kAxes[a]) == 0) axis = a;
    }
    if (axis < 0) {
      m.fail(where + "unknown column (expected <Joint>_x, _y, _z, _state or _reliability)");
    }
    const int joint = joint_index(std::string_view(col).substr(0, us));
    if (joint < 0) m.fail(where + "unknown joint '" + col.substr(0, us) + "'");
    if (seen[joint][axis]++) m.fail(where + "duplicated column");
    m.columns[c] = Column{joint, axis};
  }
  int optional[2] = {0, 0};
  for (int j = 0; j < kJointCount; ++j) optional[0] += seen[j][3], optional[1] += seen[j][4];
  m.states = optional[0] > 0;
  m.reliability = optional[1] > 0;
  for (int j = 0; j < kJointCount; ++j) {
    for (int a = 0; a < kAxisCount; ++a) {
      if (!seen[j][a] && (a < 3 || optional[a - 3] > 0)) {
        m.fail("missing column '" + std::string(kJointNames[j]) + "_" + kAxes[a] + "'");
      }
    }
  }
}

SkeletonCsvReader::~SkeletonCsvReader() = default;

bool SkeletonCsvReader::has_states() const { return impl_->states; }
bool SkeletonCsvReader::has_reliability() const { return impl_->reliability; }
const std::string& SkeletonCsvReader::name() const { return impl_->name; }
long SkeletonCsvReader::line() const { return impl_->line; }

bool SkeletonCsvReader::next(SkeletonRow* row) {
  Impl& m = *impl_;
  if (!m.read_line()) {
    if (m.rows == 0) m.line = 2, m.fail("no frames after the header");
    return false;
  }
  if (m.text.empty()) {
    // Empty lines may end the file; one before another row is a short row.
    const long empty = m.line;
    while (m.read_line()) {
      if (!m.text.empty()) {
        m.line = empty;
        m.fail("expected " + std::to_string(m.header.size()) + " fields, got 1");
      }
    }
    if (m.rows == 0) m.line = 2, m.fail("no frames after the header");
    return false;
  }
  const std::vector<std::string_view> fields = split(m.text);
  if (fields.size() != m.header.size()) {
    m.fail("expected " + std::to_string(m.header.size()) + " fields, got " +
           std::to_string(fields.size()));
  }
  SkeletonRow r;
  r.states.setConstant(2);
  r.reliability.setOnes();
  for (std::size_t c = 0; c < fields.size(); ++c) {
    const std::string_view f = fields[c];
    const std::string where = "column " + std::to_string(c + 1) + " (" + m.header[c] + "): ";
    if (c == 0) {
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), r.frame);
      if (ec != std::errc() || end != f.data() + f.size() || f.empty()) {
        m.fail(where + "expected an integer frame number, got '" + std::string(f) + "'");
      }
      continue;
    }
    double v = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || end != f.data() + f.size() || f.empty()) {
      m.fail(where + "expected a number, got '" + std::string(f) + "'");
    }
    const bool coordinate = c >= 2 && m.columns[c].axis < 3;
    if (!std::isfinite(v) && !(m.allow_nan && coordinate && std::isnan(v))) {
      m.fail(where + "not a finite number: '" + std::string(f) + "'");
    }
    if (c == 1) {
      if (m.has_previous_time && !(v > m.previous_time)) {
        m.fail(where + "time " + std::string(f) + " is not after the previous row's " +
               format_number(m.previous_time));
      }
      r.time = m.previous_time = v;
      m.has_previous_time = true;
    } else if (m.columns[c].axis == 3) {
      if (v != 0 && v != 1 && v != 2) m.fail(where + "state must be 0, 1 or 2");
      r.states[m.columns[c].joint] = static_cast<int>(v);
    } else if (m.columns[c].axis == 4) {
      if (!(v >= 0 && v <= 1)) m.fail(where + "reliability must be in [0, 1]");
      r.reliability[m.columns[c].joint] = v;
    } else {
      r.skeleton(m.columns[c].joint, m.columns[c].axis) = v;
    }
  }
  ++m.rows;
  *row = r;
  return true;
}

SkeletonCsvWriter::SkeletonCsvWriter(std::ostream& out, bool states, bool reliability,
                                     bool flush_rows)
    : out_(out), states_(states), reliability_(reliability), flush_(flush_rows) {
  out_ << "frame,time";
  for (int j = 0; j < kJointCount; ++j) {
    const std::string name(kJointNames[j]);
    out_ << ',' << name << "_x," << name << "_y," << name << "_z";
    if (states_) out_ << ',' << name << "_state";
    if (reliability_) out_ << ',' << name << "_reliability";
  }
  out_ << '\n';
  if (flush_) out_.flush();
}

void SkeletonCsvWriter::write(const SkeletonRow& row) {
  if (!row.skeleton.allFinite() || !std::isfinite(row.time) ||
      (reliability_ && !row.reliability.allFinite())) {
    throw InvalidInput("write_skeleton_csv: frame " + std::to_string(row.frame) + " is not finite");
  }
  out_ << row.frame << ',' << format_number(row.time);
  for (int j = 0; j < kJointCount; ++j) {
    for (int c = 0; c < 3; ++c) out_ << ',' << format_number(row.skeleton(j, c));
    if (states_) out_ << ',' << row.states[j];
    if (reliability_) out_ << ',' << format_number(row.reliability[j]);
  }
  out_ << '\n';
  if (flush_) out_.flush();
}

}  // namespace morphkit
