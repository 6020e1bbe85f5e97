materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - 