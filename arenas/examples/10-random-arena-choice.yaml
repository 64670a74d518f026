# randomizeArenas: the reset seed picks one of two mirrored layouts.
!ArenaConfig
randomizeArenas: true
arenas:
  0: !Arena
    t: 300
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 20, y: 0, z: 3}], rotations: [0]}
    - !Item {name: Wall, positions: [!Vector3 {x: 20, y: 0, z: 20}], rotations: [30], sizes: [!Vector3 {x: 14, y: 3, z: 1}]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 14, y: 0, z: 30}]}
  1: !Arena
    t: 300
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 20, y: 0, z: 3}], rotations: [0]}
    - !Item {name: Wall, positions: [!Vector3 {x: 20, y: 0, z: 20}], rotations: [330], sizes: [!Vector3 {x: 14, y: 3, z: 1}]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 26, y: 0, z: 30}]}
