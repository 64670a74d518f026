# A goal on a high platform seen through transparent walls; two ramps lead up.
!ArenaConfig
arenas:
  0: !Arena
    t: 600
    passMark: 1
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 20, y: 0, z: 2}], rotations: [0]}
    - !Item {name: Wall, positions: [!Vector3 {x: 20, y: 0, z: 25}], rotations: [0], sizes: [!Vector3 {x: 8, y: 3, z: 8}], colors: [!RGB {r: 90, g: 90, b: 90}]}
    - !Item {name: Ramp, positions: [!Vector3 {x: 20, y: 0, z: 16.5}, !Vector3 {x: 28.5, y: 0, z: 25}], rotations: [180, 90], sizes: [!Vector3 {x: 3, y: 3, z: 9}, !Vector3 {x: 3, y: 3, z: 9}]}
    - !Item {name: WallTransparent, positions: [!Vector3 {x: 10, y: 0, z: 25}, !Vector3 {x: 20, y: 0, z: 35}], rotations: [90, 0], sizes: [!Vector3 {x: 12, y: 4, z: 0.5}, !Vector3 {x: 12, y: 4, z: 0.5}]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 20, y: 3, z: 26}], sizes: [!Vector3 {x: 2, y: 2, z: 2}]}
