// `render --classes FILE.json`: the class table of the `semantic` pass (docs/dataset.md). Classes
// are listed in order, each with glob patterns (fnmatch: *, ?, [...]) matched against glTF node
// names (a node without a name is "nodes[i]"); class ids are 1, 2, ... in the file's order, the
// first class whose pattern matches a node wins, and nodes no class matches are 0.
//
//   {"classes": [{"name": "vehicle", "nodes": ["Car*", "Truck"]}, {"name": "tree", "nodes": ["Tree*"]}]}
//
//   Result<ClassTable> table = read_class_table("classes.json");
//   std::vector<std::uint16_t> class_of = class_of_ids(*table, scene);  // index: id pass value
#pragma once

#include "base/error.h"
#include "scene/scene.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

struct SemanticClass {
  std::string name;
  std::vector<std::string> node_patterns;
};

struct ClassTable {
  std::vector<SemanticClass> classes;  // class id = index + 1
};

// At most kMaxClasses classes (16-bit pass, 0 reserved), names unique and non-empty; errors name
// the file and the key's JSON pointer, exit 2 material.
inline constexpr std::size_t kMaxClasses = 65535;
Result<ClassTable> parse_class_table(std::string_view text, const std::string& file);
Result<ClassTable> read_class_table(const std::string& file);  // at most 1 MiB

// The class of each id pass value (glTF node index + 1; index 0 = background = class 0), for every
// node that places a mesh; ids past 65535 are not in the id pass and not in the table.
std::vector<std::uint16_t> class_of_ids(const ClassTable& table, const Scene& scene);

}  // namespace flythrough
