// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/report.h"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/errors.h"

namespace morphkit {
namespace {

// Rounds to 10 significant digits through decimal text so the printed value is that text.
double round_to_10_digits(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 10);
  double rounded = value;
  std::from_chars(text, end.ptr, rounded);
  return rounded;
}

}  // namespace

struct Report::Impl {
  nlohmann::ordered_json root = nlohmann::ordered_json::object();

  // The value at a dotted key, creating objects on the way; checks the whole key first so that a
  // bad key changes nothing.
  nlohmann::ordered_json& slot(const std::string& key) {
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
      const std::size_t dot = key.find('.', start);
      parts.push_back(key.substr(start, dot == std::string::npos ? dot : dot - start));
      if (parts.back().empty()) throw InvalidInput("Report: empty part in key '" + key + "'");
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    const nlohmann::ordered_json* probe = &root;
    for (std::size_t i = 0; i + 1 < parts.size() && probe; ++i) {
      const auto it = probe->find(parts[i]);
      probe = it == probe->end() ? nullptr : &*it;
      if (probe && !probe->is_object()) {
        throw InvalidInput("Report: key '" + key + "' is below a value that is not an object");
      }
    }
    nlohmann::ordered_json* node = &root;
    for (const std::string& part : parts) node = &(*node)[part];
    return *node;
  }
};

Report::Report() : impl_(std::make_unique<Impl>()) { impl_->root["version"] = 1; }
Report::~Report() = default;
Report::Report(Report&&) noexcept = default;
Report& Report::operator=(Report&&) noexcept = default;

void Report::set(const std::string& key, double value) {
  nlohmann::ordered_json& slot = impl_->slot(key);
  if (std::isfinite(value)) {
    slot = round_to_10_digits(value);
  } else {
    slot = nullptr;
  }
}

void Report::set(const std::string& key, int value) { impl_->slot(key) = value; }
void Report::set(const std::string& key, bool value) { impl_->slot(key) = value; }
void Report::set(const std::string& key, const std::string& value) { impl_->slot(key) = value; }
void Report::set_signed(const std::string& key, std::int64_t value) { impl_->slot(key) = value; }
void Report::set_unsigned(const std::string& key, std::uint64_t value) { impl_->slot(key) = value; }

std::string Report::to_json() const {
  return impl_->root.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace morphkit
