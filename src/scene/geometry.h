// Geometry fix-ups the loader applies so every Primitive is a plain indexed triangle list with
// normals: strip/fan to list conversion, flat normals for meshes without them, and tangents for
// normal-mapped meshes without them. Pure functions on our own types, usable without a glTF file.
//
//   std::vector<std::uint32_t> tris = flythrough::triangle_list(flythrough::Topology::Strip, strip);
//   flythrough::compute_flat_normals(prim);      // un-indexes prim, one normal per face
//   flythrough::generate_tangents(prim, 0);      // from TEXCOORD_0
#pragma once

#include "scene/scene.h"

#include <cstdint>
#include <span>
#include <vector>

namespace flythrough {

enum class Topology { Triangles, Strip, Fan };

// The triangle list for an index stream in glTF's order. Strip triangle i is
// (v[i], v[i+1+i%2], v[i+2-i%2]); fan triangle i is (v[i+1], v[i+2], v[0]); both keep the winding
// of the first triangle. Trailing indices that do not form a triangle are dropped.
std::vector<std::uint32_t> triangle_list(Topology topology, std::span<const std::uint32_t> indices);

// Gives every triangle its own three vertices (copying all attributes) and sets each vertex normal
// to its face's unit normal, normalize(cross(p1 - p0, p2 - p0)): counter-clockwise front faces get
// normals pointing toward the viewer. Degenerate triangles get (0, 0, 1). Sets normals_generated.
void compute_flat_normals(Primitive& prim);

// Per-vertex tangents from positions, normals and UV set `texcoord_set` (0 or 1), by accumulating
// each triangle's dP/du and dP/dv on its vertices, then Gram-Schmidt against the normal. The
// handedness w makes cross(normal, tangent.xyz) * w point along -dP/dv, i.e. toward decreasing v,
// which is "up" in the texture image under glTF's top-left UV origin (MikkTSpace's convention).
// Vertices without a usable UV gradient get an arbitrary unit tangent perpendicular to the normal.
// Returns false (leaving tangents empty) when the primitive lacks normals or that UV set.
bool generate_tangents(Primitive& prim, int texcoord_set);

}  // namespace flythrough
