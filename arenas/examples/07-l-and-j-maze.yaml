# L and J blocks make a small maze of movable walls.
!ArenaConfig
arenas:
  0: !Arena
    t: 500
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 3, y: 0, z: 3}], rotations: [45]}
    - !Item {name: LObject, positions: [!Vector3 {x: 12, y: 0, z: 12}, !Vector3 {x: 28, y: 0, z: 28}], rotations: [0, 180], sizes: [!Vector3 {x: 3, y: 1.5, z: 10}, !Vector3 {x: 3, y: 1.5, z: 10}]}
    - !Item {name: LObject2, positions: [!Vector3 {x: 28, y: 0, z: 12}], rotations: [90], sizes: [!Vector3 {x: 3, y: 1.5, z: 10}]}
    - !Item {name: JBlock, positions: [!Vector3 {x: 12, y: 0, z: 28}], rotations: [270], sizes: [!Vector3 {x: 3, y: 1.5, z: 10}]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 20, y: 0, z: 20}], sizes: [!Vector3 {x: 1.5, y: 1.5, z: 1.5}]}
