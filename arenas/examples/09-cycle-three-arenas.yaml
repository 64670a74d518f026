# Three arenas in one file, played in order (no randomizeArenas).
!ArenaConfig
arenas:
  0: !Arena
    t: 200
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 20, y: 0, z: 5}], rotations: [0]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 20, y: 0, z: 15}]}
  1: !Arena
    t: 200
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 20, y: 0, z: 5}], rotations: [0]}
    - !Item {name: Wall, positions: [!Vector3 {x: 20, y: 0, z: 12}], rotations: [0], sizes: [!Vector3 {x: 10, y: 2, z: 1}]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 20, y: 0, z: 18}]}
  2: !Arena
    t: 200
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 20, y: 0, z: 5}], rotations: [0]}
    - !Item {name: BadGoal, positions: [!Vector3 {x: 20, y: 0, z: 15}]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 30, y: 0, z: 15}]}
