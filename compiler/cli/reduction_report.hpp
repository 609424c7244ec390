// How `rtmor hsv` and `rtmor reduce` print what the reduction driver reports: its notes and
// the split of the kept part, as text and as JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "reduce/balancing_path.hpp"
#include "reduce/reduction_notes.hpp"

namespace rtmor::cli {

// [{"code": "kept_exactly", "message": "..."}, ...]
nlohmann::ordered_json notes_json(const ReductionNotes& notes);
// "notes" and one indented line per note; nothing when there are none.
void print_notes(const ReductionNotes& notes);
// The notes that are warnings (unresolved Hankel singular values), as "rtmor: warning: ..."
// lines on stderr, so that they are seen whatever stdout carries (a table or JSON).
void print_warnings(const ReductionNotes& notes);

// {"kept", "kept_by_proximity", "condition", "distance"} (distance null when infinite).
nlohmann::ordered_json separation_json(const SeparationReport& separation);
// "2 states kept, decoupling condition 1.1e+00, closest stable pole 14 from them"
std::string separation_text(const SeparationReport& separation);

}  // namespace rtmor::cli
