robots: [{id: r1, start: base}]
locations: {base: [0, 0], shed: [5, 0]}
descriptions:
  shed: "  "
