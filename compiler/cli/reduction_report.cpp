#include "cli/reduction_report.hpp"

#include <fmt/core.h>

#include <cmath>

namespace rtmor::cli {

nlohmann::ordered_json notes_json(const ReductionNotes& notes) {
  auto out = nlohmann::ordered_json::array();
  for (const ReductionNote& note : notes)
    out.push_back({{"code", std::string(to_string(note.code))}, {"message", note.message}});
  return out;
}

void print_notes(const ReductionNotes& notes) {
  if (notes.empty())
    return;
  fmt::print("notes\n");
  for (const ReductionNote& note : notes)
    fmt::print("  {}\n", note.message);
}

void print_warnings(const ReductionNotes& notes) {
  for (const ReductionNote& note : notes) {
    if (note.code == NoteCode::kHsvUnresolved)
      fmt::print(stderr, "rtmor: warning: {}\n", note.message);
  }
}

nlohmann::ordered_json separation_json(const SeparationReport& s) {
  nlohmann::ordered_json out;
  out["kept"] = s.kept;
  out["kept_by_proximity"] = s.kept_by_proximity;
  out["condition"] = s.condition;
  out["distance"] =
      std::isfinite(s.distance) ? nlohmann::ordered_json(s.distance) : nlohmann::ordered_json();
  return out;
}

std::string separation_text(const SeparationReport& s) {
  return fmt::format(
      "{} states kept, decoupling condition {:.2e}, closest stable pole {:.3g} "
      "from them",
      s.kept, s.condition, s.distance);
}

}  // namespace rtmor::cli
