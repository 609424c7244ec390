// What every YAML reader of rtmor (signals.yaml, the compile spec, the rig file) needs from a
// yaml-cpp node beyond yaml-cpp itself: its place in the file, and mappings without repeated keys.
#pragma once

#include <string>

#include "support/errors.hpp"

namespace YAML {
class Node;
struct Mark;
}  // namespace YAML

namespace rtmor {

// `file:line:column` of a yaml-cpp mark (which counts from 0); the file alone for a null mark.
SourceLocation yaml_location(const std::string& file, const YAML::Mark& mark);

// Refuses a mapping that gives a key twice, with an InputError at the second occurrence that
// names the first: "key 'rate_hz' appears twice in realtime (first at line 3, column 3)".
// YAML requires the keys of a mapping to be distinct, but yaml-cpp keeps both pairs of
// `{a: 1, a: 2}` in the node, so a reader that loops over the entries would let the last one
// win and one that looks a key up would take the first, both in silence. `what` names the
// mapping in the message. Keys are compared as written (scalars only; other keys are left to
// the reader, which refuses them as unknown). Linear-logarithmic in the number of keys.
void check_unique_keys(const YAML::Node& mapping, const std::string& file, const std::string& what);

}  // namespace rtmor
