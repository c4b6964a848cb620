#include "app/class_table.h"

#include "base/input_file.h"
#include "interop/gltf_file.h"
#include "pathfile/json_reads.h"

#include <fnmatch.h>

#include <algorithm>
#include <set>

namespace flythrough {

namespace {

using json_reads::Json;

constexpr std::uint64_t kMaxClassFileBytes = 1 << 20;  // a table of thousands of classes is a few KB

SemanticClass read_class(const Json& value, const std::string& where) {
  json_reads::check_object(value, where);
  SemanticClass c;
  c.name = json_reads::string_at(json_reads::at_key(value, "name", where), json_reads::child(where, "name"));
  if (c.name.empty()) read_detail::fail_at(json_reads::child(where, "name"), "a class needs a name");
  const std::string nodes_at = json_reads::child(where, "nodes");
  const Json& nodes = json_reads::at_key(value, "nodes", where);
  json_reads::check_array(nodes, nodes_at, "node name patterns");
  for (std::size_t i = 0; i < nodes.size(); ++i)
    c.node_patterns.push_back(json_reads::string_at(nodes[i], json_reads::child(nodes_at, i)));
  for (auto it = value.begin(); it != value.end(); ++it)
    if (it.key() != "name" && it.key() != "nodes")
      read_detail::fail_at(json_reads::child(where, it.key()), "unknown key (a class has name and nodes)");
  return c;
}

}  // namespace

Result<ClassTable> parse_class_table(std::string_view text, const std::string& file) {
  try {
    const Json doc = parse_json_limited(text, text.size());  // nesting and size held as for glTF
    json_reads::check_object(doc, "");
    const Json& classes = json_reads::at_key(doc, "classes", "");
    json_reads::check_array(classes, "/classes", "classes");
    if (classes.size() > kMaxClasses)
      read_detail::fail_at("/classes", std::to_string(classes.size()) + " classes; the semantic pass holds " +
                                           std::to_string(kMaxClasses));
    ClassTable table;
    std::set<std::string> names;
    for (std::size_t i = 0; i < classes.size(); ++i) {
      const std::string where = json_reads::child("/classes", i);
      table.classes.push_back(read_class(classes[i], where));
      if (!names.insert(table.classes.back().name).second)
        read_detail::fail_at(where + "/name", quoted(table.classes.back().name) + " is listed twice");
    }
    return table;
  } catch (const read_detail::Failure& failure) {
    return fail(file, failure.where, failure.what);
  } catch (const Json::parse_error& e) {
    return fail(file, "JSON", "syntax error: " + one_line(e.what()));
  }
}

Result<ClassTable> read_class_table(const std::string& file) {
  Result<InputFile> in = open_input_file(file);
  if (!in) return fail(in.error());
  if (in->size() > kMaxClassFileBytes)
    return fail(file, "file", "too large (" + std::to_string(in->size()) + " bytes; a class table is at most 1 MiB)");
  std::string text(in->size(), '\0');
  if (read_fully(in->fd(), text.data(), text.size()) != text.size()) return fail(file, "file", "cannot read it whole");
  return parse_class_table(text, file);
}

std::vector<std::uint16_t> class_of_ids(const ClassTable& table, const Scene& scene) {
  std::vector<std::uint16_t> class_of(1, 0);
  for (const DrawInstance& d : scene.draws) {
    if (d.node < 0 || d.node > 65534) continue;
    const std::size_t id = std::size_t(d.node) + 1;
    if (class_of.size() <= id) class_of.resize(id + 1, 0);
    const std::string name = d.node_name.empty() ? "nodes[" + std::to_string(d.node) + "]" : d.node_name;
    for (std::size_t c = 0; c < table.classes.size() && class_of[id] == 0; ++c) {
      const auto& patterns = table.classes[c].node_patterns;
      if (std::any_of(patterns.begin(), patterns.end(),
                      [&](const std::string& p) { return ::fnmatch(p.c_str(), name.c_str(), 0) == 0; }))
        class_of[id] = std::uint16_t(c + 1);
    }
  }
  return class_of;
}

}  // namespace flythrough
