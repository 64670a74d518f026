# The reference frames' close-up (tools/make_reference_frames.py): the three goal kinds,
# a coloured wall and a light block in front of the agent, on the sand, before the fence.
!ArenaConfig
arenas:
  0: !Arena
    t: 100
    items:
    - !Item
      name: Agent
      positions: [!Vector3 {x: 20, y: 0, z: 13}]
      rotations: [0]
    - !Item
      name: GoodGoal
      positions: [!Vector3 {x: 18, y: 0, z: 18}]
      sizes: [!Vector3 {x: 2, y: 2, z: 2}]
    - !Item
      name: BadGoal
      positions: [!Vector3 {x: 22, y: 0, z: 18}]
      sizes: [!Vector3 {x: 2, y: 2, z: 2}]
    - !Item
      name: GoodGoalMulti
      positions: [!Vector3 {x: 20, y: 0, z: 21}]
      sizes: [!Vector3 {x: 2, y: 2, z: 2}]
    - !Item
      name: LightBlock
      positions: [!Vector3 {x: 15.5, y: 0, z: 20}]
      rotations: [30]
      sizes: [!Vector3 {x: 2, y: 2, z: 2}]
    - !Item
      name: Wall
      positions: [!Vector3 {x: 24, y: 0, z: 25}]
      rotations: [0]
      sizes: [!Vector3 {x: 8, y: 2, z: 1}]
      colors: [!RGB {r: 60, g: 60, b: 220}]
