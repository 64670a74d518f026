# A ramp onto a wall bridging a death zone; the goal waits beyond it.
!ArenaConfig
arenas:
  0: !Arena
    timeLimit: 500
    passMark: 0
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 20, y: 0, z: 3}], rotations: [0]}
    - !Item {name: DeathZone, positions: [!Vector3 {x: 20, y: 0, z: 20}], rotations: [0], sizes: [!Vector3 {x: 40, y: 0, z: 8}]}
    - !Item {name: Ramp, positions: [!Vector3 {x: 20, y: 0, z: 12}], rotations: [180], sizes: [!Vector3 {x: 4, y: 2, z: 6}]}
    - !Item {name: Wall, positions: [!Vector3 {x: 20, y: 0, z: 20}], rotations: [0], sizes: [!Vector3 {x: 4, y: 2, z: 10}]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 20, y: 0, z: 34}], sizes: [!Vector3 {x: 2, y: 2, z: 2}]}
