// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/binary_gp_model.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/errors.h"
#include "core/posture/joint_features.h"
#include "formats/format_error.h"
#include "formats/input_name.h"
#include "formats/read_text_file.h"

namespace morphkit {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMagicBytes = sizeof kGpModelBinaryMagic - 1;
// The model's own version, as the JSON "version": 2 added the tracking-state features.
constexpr std::uint32_t kModelVersion = 2;

// Bytes in little-endian order whatever the host's order, so files move between machines.
class Writer {
public:
  explicit Writer(std::ostream& out) : out_(out) {}
  void bytes(const void* p, std::size_t n) {
    buffer_.append(static_cast<const char*>(p), n);
    if (buffer_.size() >= (1u << 16)) flush();
  }
  void u8(std::uint8_t v) { bytes(&v, 1); }
  void u32(std::uint32_t v) {
    unsigned char b[4];
    for (int i = 0; i < 4; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
    bytes(b, 4);
  }
  void u64(std::uint64_t v) {
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
    bytes(b, 8);
  }
  void f64(double v) {
    if (!std::isfinite(v)) {
      throw InvalidInput("write_gp_model_binary: non-finite number in the model");
    }
    if (v == 0) v = 0;  // -0 -> 0, as the JSON writer does
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    u64(bits);
  }
  /// Row after row; of row i only its first i + 1 entries when `lower`.
  void rows(const Eigen::MatrixXd& M, bool lower = false) {
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      const Eigen::Index n = lower ? i + 1 : M.cols();
      for (Eigen::Index k = 0; k < n; ++k) f64(M(i, k));
    }
  }
  template <class V>
  void vector(const V& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) f64(v[i]);
  }
  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

private:
  std::ostream& out_;
  std::string buffer_;
};

std::string at_index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// Reads the file through a 64 KiB window (holding a copy of the whole file cost as much time in
// page faults as the parsing), checking each size against the bytes left before using it.
class Reader {
public:
  /// `size`: the bytes the stream holds, known before reading.
  Reader(std::string name, std::istream& in, std::size_t size)
      : name_(std::move(name)), in_(in), size_(size), window_(std::size_t{1} << 16) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw FormatError(name_, field.empty() ? problem : field + ": " + problem);
  }
  std::size_t left() const { return size_ - pos_; }
  std::size_t offset() const { return pos_; }
  /// Fails unless `count` items of `item` bytes are left, without overflowing.
  void need(std::size_t count, std::size_t item, const std::string& field) const {
    if (count > left() / item) {
      const unsigned long long total = static_cast<unsigned long long>(count) * item;
      const bool overflow = count != 0 && total / count != item;
      fail(field, "truncated: needs " + (overflow ? std::string("more") : std::to_string(total)) +
                      " bytes at offset " + std::to_string(pos_) + ", " + std::to_string(left()) +
                      " left");
    }
  }
  /// The next n <= 64 KiB bytes, contiguous, valid until the next call.
  const unsigned char* take(std::size_t n, const std::string& field) {
    need(n, 1, field);
    if (end_ - begin_ < n) refill(n, field);
    const unsigned char* p = window_.data() + begin_;
    begin_ += n;
    pos_ += n;
    return p;
  }
  std::uint8_t u8(const std::string& field) { return *take(1, field); }
  std::uint32_t u32(const std::string& field) {
    const unsigned char* b = take(4, field);
    return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 |
           std::uint32_t{b[3]} << 24;
  }
  std::uint64_t u64(const std::string& field) {
    const unsigned char* b = take(8, field);
    return load64(b);
  }
  /// An integer in [lo, hi].
  std::uint32_t integer(const std::string& field, std::uint32_t lo, std::uint32_t hi) {
    const std::uint32_t v = u32(field);
    if (v < lo || v > hi) {
      fail(field, "integer " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
    }
    return v;
  }
  bool boolean(const std::string& field) {
    const std::uint8_t v = u8(field);
    if (v > 1) fail(field, "expected 0 or 1, got " + std::to_string(v));
    return v == 1;
  }
  double f64(const std::string& field) {
    double v;
    doubles(&v, 1, field);
    return v;
  }
  /// `count` finite doubles into `out` (row `row` of `field` when row >= 0, for the messages);
  /// the caller has checked need(count, 8) if it allocated.
  void doubles(double* out, std::size_t count, const std::string& field, long row = -1) {
    if (count > left() / 8) {  // the row's name only on failure: this loop reads every number
      need(count, 8, row < 0 ? field : at_index(field, static_cast<std::size_t>(row)));
    }
    for (std::size_t done = 0; done < count;) {
      const std::size_t k = std::min(count - done, window_.size() / 8);
      const unsigned char* b = take(8 * k, field);
      for (std::size_t i = 0; i < k; ++i) {
        const std::uint64_t bits = load64(b + 8 * i);
        std::memcpy(out + done + i, &bits, 8);
        if (!std::isfinite(out[done + i])) {
          const std::string at = row < 0 ? field : at_index(field, static_cast<std::size_t>(row));
          fail(count == 1 && row < 0 ? at : at_index(at, done + i),
               "not a finite number (NaN or infinity)");
        }
      }
      done += k;
    }
  }

private:
  static std::uint64_t load64(const unsigned char* b) {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = v << 8 | b[i];
    return v;
  }

  // Moves the unread bytes to the front and reads up to the window's size, never past size_.
  void refill(std::size_t n, const std::string& field) {
    const std::size_t rest = end_ - begin_;
    std::memmove(window_.data(), window_.data() + begin_, rest);
    begin_ = 0;
    end_ = rest;
    const std::size_t want = std::min(window_.size() - rest, left() - rest);
    in_.read(reinterpret_cast<char*>(window_.data() + rest), static_cast<std::streamsize>(want));
    end_ += static_cast<std::size_t>(in_.gcount());
    if (end_ < n) fail(field, "read error: the file is shorter than its size (changed meanwhile?)");
  }

  std::string name_;
  std::istream& in_;
  std::size_t size_;
  std::size_t pos_ = 0;  ///< bytes taken
  std::vector<unsigned char> window_;
  std::size_t begin_ = 0, end_ = 0;  ///< the unread bytes held in window_
};

double positive(Reader& in, const std::string& field, bool zero_ok) {
  const double x = in.f64(field);
  if (!(x > 0) && !(zero_ok && x == 0)) in.fail(field, zero_ok ? "must be >= 0" : "must be > 0");
  return x;
}

// n by cols, row after row (the first i + 1 entries of row i when lower); the bytes are checked
// before the matrix is allocated.
Eigen::MatrixXd read_rows(Reader& in, std::size_t n, std::size_t cols, const std::string& field,
                          bool lower = false) {
  const std::size_t count = lower ? n * (n + 1) / 2 : n * cols;  // n is bounded by the file size
  in.need(count, 8, field);
  Eigen::MatrixXd M =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(cols));
  std::vector<double> row(cols);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = lower ? i + 1 : cols;
    in.doubles(row.data(), k, field, static_cast<long>(i));
    for (std::size_t c = 0; c < k; ++c)
      M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) = row[c];
  }
  return M;
}

}  // namespace

void write_gp_model_binary(std::ostream& out, const PostureModel& model) {
  if (model.joints.size() != static_cast<std::size_t>(kJointCount)) {
    throw InvalidInput("write_gp_model_binary: the model needs 20 joints");
  }
  Writer w(out);
  w.bytes(kGpModelBinaryMagic, kMagicBytes);
  w.u32(kGpModelBinaryVersion);
  w.u32(kModelVersion);
  const PostureModelOptions& o = model.options;
  w.u32(static_cast<std::uint32_t>(o.mixture.regions));
  w.u32(static_cast<std::uint32_t>(o.mixture.samples));
  w.u32(static_cast<std::uint32_t>(o.mixture.nearest));
  w.f64(o.mixture.budget_kl);
  w.u64(o.mixture.seed);
  w.u32(static_cast<std::uint32_t>(o.mixture.fit.max_iterations));
  w.u8(o.full ? 1 : 0);
  w.u8(o.incremental ? 1 : 0);
  w.u32(static_cast<std::uint32_t>(kJointCount));
  for (int j = 0; j < kJointCount; ++j) {
    w.u8(static_cast<std::uint8_t>(kJointNames[j].size()));
    w.bytes(kJointNames[j].data(), kJointNames[j].size());
  }
  w.rows(model.reference);
  for (int j = 0; j < kJointCount; ++j) {
    const LocalGpMixture& mix = model.joints[j];
    w.u32(static_cast<std::uint32_t>(mix.regions()[0].centre.size()));
    w.u32(static_cast<std::uint32_t>(mix.regions().size()));
    for (const LocalGpMixture::Region& r : mix.regions()) {
      const GpHyperparameters& h = r.gp.hyperparameters();
      w.u32(static_cast<std::uint32_t>(r.gp.inputs().rows()));
      w.vector(r.centre);
      w.f64(h.theta0);
      w.f64(h.theta1);
      w.f64(h.beta);
      w.vector(h.w);
      w.rows(r.gp.inputs());
      w.rows(r.gp.targets());
      w.rows(r.gp.cholesky(), true);
      w.rows(r.gp.alpha());
    }
  }
  w.flush();
}

PostureModel read_gp_model_binary(const std::string& path) {
  const std::string name = input_name(path);
  // A regular file streams; stdin, a pipe or a device is read whole first, for its size (and
  // read_text_file() names what is wrong with a path that is no file).
  std::error_code ec;
  const bool regular = path != "-" && fs::is_regular_file(path, ec);
  const std::uintmax_t file_size = regular ? fs::file_size(path, ec) : 0;
  std::ifstream file;
  std::istringstream whole;
  std::size_t size = 0;
  if (regular && !ec) {
    if (file_size > kMaxGpModelBinaryBytes) {
      throw FormatError(name, "file over the size limit of " +
                                  std::to_string(kMaxGpModelBinaryBytes >> 20) + " MiB");
    }
    file.open(path, std::ios::binary);
    if (!file) throw FormatError(name, "cannot open: " + std::string(std::strerror(errno)));
    size = static_cast<std::size_t>(file_size);
  } else {
    const std::string data = read_text_file(path, kMaxGpModelBinaryBytes);
    size = data.size();
    whole.str(data);
  }
  Reader in(name, regular && !ec ? static_cast<std::istream&>(file) : whole, size);
  if (in.left() < kMagicBytes ||
      std::memcmp(in.take(kMagicBytes, "magic"), kGpModelBinaryMagic, kMagicBytes) != 0) {
    in.fail("", "not a binary posture model (wrong magic)");
  }
  const std::uint32_t version = in.u32("version");
  if (version != kGpModelBinaryVersion) {
    in.fail("version", "unsupported binary model version " + std::to_string(version) +
                           " (this build reads version " + std::to_string(kGpModelBinaryVersion) +
                           ")");
  }
  const std::uint32_t model_version = in.u32("model_version");
  if (model_version == 1) {
    in.fail("model_version",
            "a version 1 model, without the tracking-state features of version 2: "
            "train it again with posture-train");
  }
  if (model_version != kModelVersion) {
    in.fail("model_version", "unsupported model version " + std::to_string(model_version) +
                                 " (this build reads version 2)");
  }
  PostureModel model;
  LocalGpMixtureOptions& mo = model.options.mixture;
  mo.regions = static_cast<int>(in.integer("options.regions", 1, 1000000));
  mo.samples = static_cast<int>(in.integer("options.samples", 0, 1000000));
  mo.nearest = static_cast<int>(in.integer("options.nearest", 1, 1000000));
  mo.budget_kl = positive(in, "options.budget_kl", true);
  mo.seed = in.u64("options.seed");
  if (mo.seed > 2147483647) {
    in.fail("options.seed", "integer " + std::to_string(mo.seed) + " out of range [0, 2147483647]");
  }
  mo.fit.max_iterations = static_cast<int>(in.integer("options.max_iterations", 0, 1000000));
  model.options.full = in.boolean("options.full");
  model.options.incremental = in.boolean("options.incremental");
  const bool grown = model.options.incremental;

  in.integer("joints", kJointCount, kJointCount);
  for (int j = 0; j < kJointCount; ++j) {
    const std::string at = at_index("joints", j);
    const std::size_t length = in.u8(at);
    const unsigned char* text = in.take(length, at);
    if (std::string(reinterpret_cast<const char*>(text), length) != kJointNames[j]) {
      in.fail(at, "expected \"" + std::string(kJointNames[j]) + "\" (SDK order)");
    }
  }
  model.reference = read_rows(in, kJointCount, 3, "reference_skeleton");
  for (int j = 0; j < kJointCount; ++j) {
    const std::string at = at_index("models", j);
    const std::uint32_t d = static_cast<std::uint32_t>(joint_feature_dimension(j));
    in.integer(at + ".feature_dimension", d, d);
    const std::string rat = at + ".regions";
    const std::uint32_t count = in.u32(rat);
    if (!grown && count != static_cast<std::uint32_t>(mo.regions)) {
      in.fail(rat,
              "expected " + std::to_string(mo.regions) + " regions, got " + std::to_string(count));
    }
    if (grown && count < static_cast<std::uint32_t>(mo.regions)) {
      in.fail(rat, "fewer regions than options.regions");
    }
    // The smallest region: n, centre, theta0, theta1, beta, w and one sample (d inputs, 3
    // targets, 1 Cholesky entry, 3 alphas).
    in.need(count, 4 + 8 * (3 * std::size_t{d} + 10), rat);
    std::vector<LocalGpMixture::Region> rs;
    rs.reserve(count);
    for (std::size_t q = 0; q < count; ++q) {
      const std::string qa = at_index(rat, q);
      const auto f = [&](const char* key) { return qa + "." + key; };
      const std::size_t n = in.u32(f("inputs"));
      if (n < 1) in.fail(f("inputs"), "a local model needs at least one sample");
      if (mo.samples > 0 && !model.options.full && !grown &&
          n > static_cast<std::size_t>(mo.samples)) {
        in.fail(f("inputs"), "more samples than options.samples");
      }
      // Every sample takes d inputs, 3 targets, 3 alphas and at least one Cholesky entry; this
      // bounds n by the file size before n (n + 1) / 2 is formed.
      in.need(n, 8 * (d + 7), f("inputs"));
      Eigen::RowVectorXd centre(d);
      in.doubles(centre.data(), d, f("centre"));
      GpHyperparameters h;
      h.theta0 = positive(in, f("theta0"), false);
      h.theta1 = positive(in, f("theta1"), true);
      h.beta = positive(in, f("beta"), false);
      h.w.resize(d);
      in.doubles(h.w.data(), d, f("w"));
      for (std::uint32_t k = 0; k < d; ++k) {
        if (!(h.w[k] > 0)) in.fail(at_index(f("w"), k), "must be > 0");
      }
      Eigen::MatrixXd X = read_rows(in, n, d, f("inputs"));
      Eigen::MatrixXd Y = read_rows(in, n, 3, f("targets"));
      Eigen::MatrixXd L = read_rows(in, n, n, f("cholesky"), true);
      for (std::size_t i = 0; i < n; ++i) {
        if (!(L(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) > 0)) {
          in.fail(at_index(at_index(f("cholesky"), i), i), "diagonal must be > 0");
        }
      }
      Eigen::MatrixXd A = read_rows(in, n, 3, f("alpha"));
      rs.push_back({centre, GaussianProcess::from_parts(std::move(X), std::move(Y), std::move(h),
                                                        std::move(L), std::move(A))});
    }
    model.joints.emplace_back(std::move(rs), mo.nearest);
  }
  if (in.left() != 0) {
    in.fail("", std::to_string(in.left()) + " trailing bytes after the model at offset " +
                    std::to_string(in.offset()));
  }
  return model;
}

}  // namespace morphkit
