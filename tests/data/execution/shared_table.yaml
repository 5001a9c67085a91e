# Two robots at one table; only the long task uses the shelf resource, so the table is a
# single-server place for it alone: the short tasks there must not wait or make room for it.
format: fleet-mission/1
name: shared-table
robots:
  - {id: a, capabilities: [navigate, work], speed: 1.0, start: home}
  - {id: b, capabilities: [navigate, work], speed: 1.0, start: home}
locations:
  home: [0, 0]
  table: [10, 0]
resources: {shelf: 1}
tasks:
  - {id: short1, duration: 5, requires: [work], location: table}
  - {id: short2, duration: 5, requires: [work], location: table, after: [short1]}
  - {id: long, duration: 60, requires: [work], location: table, uses: [shelf]}
