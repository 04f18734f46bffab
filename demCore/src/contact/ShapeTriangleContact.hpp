// Narrow phase between a convex body (a superquadric, or a sphere) and a triangle mesh: one contact
// per face, edge or vertex the body presses into, each with its penetration depth along its own
// direction (docs/models/meshWalls.md, "Superquadrics against meshes").
//
// With h the body's support function (shapes/SupportFunction.hpp) and x its centre, the overlap
// of the body with a feature F along a unit direction u (from the wall into the body) is
//
//   f_F(u) = max over y in F of y.u  -  (x.u - h(-u)),
//
// how far the feature reaches past the body's lowest point along u. Each feature takes the least
// over the directions of its normal cone (the directions along which it is the outermost part of
// the surface), and owns the contact only where that least value is an interior minimum:
//
//  - a face (plane normal n towards the body): u = n, overlap h(-n) - (x - v0).n, the deepest
//    point d = x + s(-n) (the support point); the face owns it if d lies over the triangle.
//  - an edge (a, b): u square to the edge within the wedge between its faces' normals, f(u) =
//    h(-u) + (a - x).u minimised over that arc (Newton on the angle inside a bracket); the edge
//    owns it if d lies beyond all its faces (so that no face does: the same number decides both)
//    and its projection on the edge falls between a and b.
//  - a vertex v: the depth of the point v in the body (ShapeContact with a point body); the
//    vertex owns it if the direction lies in its normal cone (no edge from v leads deeper).
//
// Flat features own nothing: triangles joined across flat edges (TriangleMesh::kFlatAngle) form
// a plane piece, and all of them decide ownership with the support point of one of them, so
// that exactly one of them owns the touch wherever it is (the support point of a blocky shape
// jumps far for a tiny change of direction near its flat faces, and the faces of a tessellated
// plane differ by round-off). A convex body touching a plane piece touches it once: an edge or
// vertex on the rim of a piece that owns a touch owns none.
#pragma once

#include "contact/ShapeContact.hpp"
#include "mesh/TriangleMesh.hpp"

#include <cstdint>

namespace dem {

/// One contact of a body with a mesh, in the mesh's frame.
struct MeshShapeTouch {
    Vec3 normal;               ///< unit, from the mesh into the body
    double overlap = 0.0;      ///< > 0
    Vec3 point;                ///< the middle of the overlap
    std::int32_t feature = 0;  ///< faces [0, nT), edges [nT, nT + nE), vertices after them
    std::int32_t triangle = 0; ///< a triangle of the feature (the one facing the body most)
};

/// The contacts of `body` (in the mesh's frame; `radius` its bounding radius) with the mesh,
/// deepest first; writes at most maxOut and returns how many. A pure query (thread-safe).
/// among: look only at these triangles (ascending; TriangleMesh::nearestPointsAmong), not the
/// whole mesh.
int shapeMeshContacts(const TriangleMesh& mesh, const ContactBody& body, MeshShapeTouch* out,
                      int maxOut, const std::int32_t* among = nullptr, std::size_t nAmong = 0);

} // namespace dem
