# Light and heavy boxes stacked at the top of a ramp, some placed in mid-air to fall.
!ArenaConfig
arenas:
  0: !Arena
    t: 300
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 20, y: 0, z: 3}], rotations: [0]}
    - !Item {name: Ramp, positions: [!Vector3 {x: 20, y: 0, z: 15}], rotations: [180], sizes: [!Vector3 {x: 8, y: 3, z: 10}]}
    - !Item {name: Cardbox1, positions: [!Vector3 {x: 19, y: 3, z: 21}, !Vector3 {x: 21, y: 3, z: 21}, !Vector3 {x: 20, y: 5, z: 21}]}
    - !Item {name: Cardbox2, positions: [!Vector3 {x: 20, y: 0, z: 24}], sizes: [!Vector3 {x: 3, y: 3, z: 3}]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 20, y: 0, z: 34}]}
