# A goal inside a hollow box: push the box off it.
!ArenaConfig
arenas:
  0: !Arena
    t: 300
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 20, y: 0, z: 5}], rotations: [0]}
    - !Item {name: HollowBox, positions: [!Vector3 {x: 20, y: 0, z: 20}], rotations: [0], sizes: [!Vector3 {x: 4, y: 2, z: 4}]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 20, y: 0, z: 20}], sizes: [!Vector3 {x: 1, y: 1, z: 1}]}
