materials:
  m: {lambda: 1.0e6, mu: 1.0e