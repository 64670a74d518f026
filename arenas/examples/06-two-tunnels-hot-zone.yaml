# Two tunnels, one opaque and one transparent, over a hot zone; the goal is in the opaque one.
!ArenaConfig
arenas:
  0: !Arena
    t: 500
    pass_mark: 0
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 20, y: 0, z: 3}], rotations: [0]}
    - !Item {name: HotZone, positions: [!Vector3 {x: 20, y: 0, z: 20}], rotations: [0], sizes: [!Vector3 {x: 30, y: 0, z: 12}]}
    - !Item {name: CylinderTunnel, positions: [!Vector3 {x: 12, y: 0, z: 20}], rotations: [0], sizes: [!Vector3 {x: 6, y: 6, z: 10}], colors: [!RGB {r: 120, g: 90, b: 60}]}
    - !Item {name: CylinderTunnelTransparent, positions: [!Vector3 {x: 28, y: 0, z: 20}], rotations: [0], sizes: [!Vector3 {x: 6, y: 6, z: 10}]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 12, y: 0, z: 20}]}
