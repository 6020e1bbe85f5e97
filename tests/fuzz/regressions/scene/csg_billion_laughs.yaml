# 2^20 box leaves from 21 aliased lines: stopped by the shape count, not the depth.
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
defs:
  - &a0 {type: box, size: [1, 1, 1]}
  - &a1 {type: union, shapes: [*a0, *a0]}
  - &a2 {type: union, shapes: [*a1, *a1]}
  - &a3 {type: union, shapes: [*a2, *a2]}
  - &a4 {type: union, shapes: [*a3, *a3]}
  - &a5 {type: union, shapes: [*a4, *a4]}
  - &a6 {type: union, shapes: [*a5, *a5]}
  - &a7 {type: union, shapes: [*a6, *a6]}
  - &a8 {type: union, shapes: [*a7, *a7]}
  - &a9 {type: union, shapes: [*a8, *a8]}
  - &a10 {type: union, shapes: [*a9, *a9]}
  - &a11 {type: union, shapes: [*a10, *a10]}
  - &a12 {type: union, shapes: [*a11, *a11]}
  - &a13 {type: union, shapes: [*a12, *a12]}
  - &a14 {type: union, shapes: [*a13, *a13]}
  - &a15 {type: union, shapes: [*a14, *a14]}
  - &a16 {type: union, shapes: [*a15, *a15]}
  - &a17 {type: union, shapes: [*a16, *a16]}
  - &a18 {type: union, shapes: [*a17, *a17]}
  - &a19 {type: union, shapes: [*a18, *a18]}
  - &a20 {type: union, shapes: [*a19, *a19]}
bodies:
  - shape: *a20
    mesh_size: 0.05
    material: m
