#include "common/io/summary.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "common/io/atomic_file.hpp"

namespace mpsfsi {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);  // UTF-8 bytes pass through
        }
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string summary_json(const RunSummary& s) {
  const char* kinds[4] = {"fluid", "wall", "dummy", "solid"};
  std::string j = "{\n";
  j += "  \"scene\": " + json_string(s.scene) + ",\n";
  j += "  \"version\": " + json_string(s.version) + ",\n";
  j += "  \"status\": " + json_string(s.status) + ",\n";
  j += "  \"message\": " + json_string(s.message) + ",\n";
  j += "  \"warnings\": [";
  for (std::size_t i = 0; i < s.warnings.size(); ++i) j += std::string(i ? ", " : "") + json_string(s.warnings[i]);
  j += "],\n";
  j += "  \"events\": [";
  for (std::size_t i = 0; i < s.events.size(); ++i) j += std::string(i ? ", " : "") + json_string(s.events[i]);
  j += "],\n";
  j += "  \"particles\": {";
  std::size_t total = 0;
  for (int k = 0; k < 4; ++k) {
    j += std::string(k ? ", " : "") + "\"" + kinds[k] + "\": " + std::to_string(s.counts[k]);
    total += s.counts[k];
  }
  j += ", \"total\": " + std::to_string(total) + "},\n";
  j += "  \"steps\": " + std::to_string(s.steps) + ",\n";
  j += "  \"physical_time\": " + json_number(s.physical_time) + ",\n";
  j += "  \"wall_time\": " + json_number(s.wall_time) + ",\n";
  j += "  \"threads\": " + std::to_string(s.threads) + ",\n";
  j += "  \"phases\": {";
  for (std::size_t i = 0; i < s.phases.size(); ++i)
    j += std::string(i ? ", " : "") + json_string(s.phases[i].first) + ": " + json_number(s.phases[i].second);
  j += "},\n";
  j += "  \"checks\": [";
  // A run that did not finish passes nothing: a blow-up has no checks, and "true when
  // there are none" read as a pass to a script that looked at this field alone.
  bool all = s.status == "finished";
  for (std::size_t i = 0; i < s.checks.size(); ++i) {
    const Check& c = s.checks[i];
    all = all && c.pass;
    j += std::string(i ? "," : "") + "\n    {\"name\": " + json_string(c.name) +
         ", \"measured\": " + json_number(c.measured) + ", \"reference\": " + json_number(c.reference) +
         ", \"error\": " + json_number(c.error) + ", \"tolerance\": " + json_number(c.tolerance) +
         ", \"relative\": " + (c.relative ? "true" : "false") + ", \"pass\": " + (c.pass ? "true" : "false") +
         ", \"note\": " + json_string(c.note) + "}";
  }
  j += s.checks.empty() ? "],\n" : "\n  ],\n";
  j += std::string("  \"all_checks_pass\": ") + (all ? "true" : "false");
  for (const auto& [key, value] : s.extra)
    j += ",\n  " + json_string(key) + ": " + (value.empty() ? std::string("null") : value);
  j += "\n}\n";
  return j;
}

void write_summary_json(const std::filesystem::path& file, const RunSummary& summary) {
  write_file_atomic(file, summary_json(summary));
}

}  // namespace mpsfsi
