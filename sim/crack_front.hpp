#pragma once
// Crack fronts (the paper's future work, sec. 7; docs/crack_fronts.md): where a crack
// already runs, it should advance at the material's toughness, while a new crack
// elsewhere may be asked to need more.
//
// What the mesh knows of a crack: every face a node split opens is a boundary face (no
// other element shares it) whose TetMesh::originalFaces bit is clear, a fracture face.
// The words used here:
//  - a body "has a crack" when any of its elements has a fracture face;
//  - a node is on a crack front when one of its elements has a fracture face. That is
//    every corner of an element touching the crack surface: the crack's tip line (the
//    rim of the last split, where the two sides of the crack still share their nodes),
//    the old nodes one element ahead of it (the far ends of the edges that split cut,
//    often the next to fail, since bisection nodes have small stars), and the nodes on
//    the two faces behind the tip and one element deep under them. Behind the tip the
//    crack's faces are free, so a node there that fails is the crack turning or
//    branching, which the paper's rule allows anyway.
#include <cstdint>
#include <span>

#include "sim/tet_mesh.hpp"

namespace fracture::sim {

// True when local face `face` of `element` (opposite local node `face`) is a fracture
// face: not original surface and shared by no other element (found through the
// incidence of the face's first node, so O(node degree)).
bool isFractureFace(const TetMesh& mesh, int32_t element, int face);
// True when one of the node's elements has a fracture face (O(degree^2)).
bool onCrackFront(const TetMesh& mesh, int32_t node);
// True when any element has a fracture face (O(elements x degree)).
bool hasCrack(const TetMesh& mesh);
// True when one of `elements` has a fracture face (after a split: its touched elements).
bool hasFractureFace(const TetMesh& mesh, std::span<const int32_t> elements);

}  // namespace fracture::sim
