# Three gold goals, each cupped by a U block that must be pushed or walked around.
!ArenaConfig
arenas:
  0: !Arena
    t: 600
    pass_mark: 2
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 20, y: 0, z: 2}], rotations: [0]}
    - !Item
      name: UObject
      positions: [!Vector3 {x: 10, y: 0, z: 20}, !Vector3 {x: 20, y: 0, z: 30}, !Vector3 {x: 30, y: 0, z: 20}]
      rotations: [0, 90, 180]
      sizes: [!Vector3 {x: 4, y: 1, z: 5}, !Vector3 {x: 4, y: 1, z: 5}, !Vector3 {x: 4, y: 1, z: 5}]
    - !Item
      name: GoodGoalMulti
      positions: [!Vector3 {x: 10, y: 0, z: 20}, !Vector3 {x: 20, y: 0, z: 30}, !Vector3 {x: 30, y: 0, z: 20}]
      sizes: [!Vector3 {x: 1, y: 1, z: 1}, !Vector3 {x: 1, y: 1, z: 1}, !Vector3 {x: 1, y: 1, z: 1}]
