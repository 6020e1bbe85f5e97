# Benchmark 3: an elastic sphere hits a rigid plane at 1 m/s (gravity off, so the
# impact speed is exact). Hertz, with E* = E / (1 - nu^2) and m = rho 4/3 pi R^3:
# approach delta = (15 m v^2 / (16 E* sqrt R))^(2/5) = 2.09 mm (delta / R = 4%),
# peak force 4/3 E* sqrt(R) delta^(3/2) = 313 N, contact time 2.9432 delta / v = 6.15 ms.
# The contact time is 7 times the sphere's wave transit 2R/c, so the quasi-static
# Hertz picture holds to a few percent. The plane is a penalty (no damping here):
# its compliance adds to the sphere's, so a stiff plane is asked for.
name: hertz_sphere
duration: 0.02
gravity: [0, 0, 0]
integrator: {method: symplectic_euler, time_step: auto}
materials:
  rubber:
    youngs_modulus: 1.0e7
    poisson_ratio: 0.3
    density: 1000
bodies:
  - name: ball
    shape: {type: sphere, radius: 0.05}
    mesh_size: 0.006
    material: rubber
    position: [0, 0, 0.0505]   # 0.5 mm above the plane
    velocity: [0, 0, -1]
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    damping: 0
    restitution: 1          # Hertz's contact is elastic: no rebound damper
measure:
  type: hertz_contact
