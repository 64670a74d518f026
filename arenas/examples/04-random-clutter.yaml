# Everything random: positions, sizes, rotations and colours; overlapping draws are retried or dropped.
!ArenaConfig
arenas:
  0: !Arena
    t: 300
    items:
    - !Item {name: Agent}
    - !Item {name: Wall, positions: [!Vector3 {x: -1, y: 0, z: -1}, !Vector3 {x: -1, y: 0, z: -1}, !Vector3 {x: -1, y: 0, z: -1}]}
    - !Item {name: HeavyBlock, positions: [!Vector3 {x: -1, y: 0, z: -1}, !Vector3 {x: -1, y: 0, z: -1}]}
    - !Item {name: LightBlock, sizes: [!Vector3 {x: -1, y: 1, z: -1}, !Vector3 {x: 2, y: -1, z: 2}]}
    - !Item {name: GoodGoal}
    - !Item {name: BadGoal, sizes: [!Vector3 {x: -1, y: -1, z: -1}]}
