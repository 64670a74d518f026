# One of every supported type, old and new names mixed, in one arena.
!ArenaConfig
canChangePerspective: false
arenas:
  0: !Arena
    timeLimit: 1000
    passMark: 0
    blackouts: [100, 120]
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 2, y: 0, z: 2}], rotations: [45]}
    - !Item {name: Wall, positions: [!Vector3 {x: 10, y: 0, z: 35}], rotations: [0], sizes: [!Vector3 {x: 6, y: 2, z: 1}]}
    - !Item {name: WallTransparent, positions: [!Vector3 {x: 30, y: 0, z: 35}], rotations: [0], sizes: [!Vector3 {x: 6, y: 2, z: 1}]}
    - !Item {name: Ramp, positions: [!Vector3 {x: 35, y: 0, z: 5}], rotations: [90], sizes: [!Vector3 {x: 4, y: 1, z: 4}]}
    - !Item {name: CylinderTunnel, positions: [!Vector3 {x: 10, y: 0, z: 20}], rotations: [0], sizes: [!Vector3 {x: 4, y: 4, z: 6}]}
    - !Item {name: CylinderTunnelTransparent, positions: [!Vector3 {x: 30, y: 0, z: 20}], rotations: [45], sizes: [!Vector3 {x: 4, y: 4, z: 6}]}
    - !Item {name: LightBlock, positions: [!Vector3 {x: 15, y: 0, z: 10}]}
    - !Item {name: HeavyBlock, positions: [!Vector3 {x: 25, y: 0, z: 10}]}
    - !Item {name: UBlock, positions: [!Vector3 {x: 5, y: 0, z: 28}], rotations: [0]}
    - !Item {name: LBlock, positions: [!Vector3 {x: 35, y: 0, z: 28}], rotations: [0]}
    - !Item {name: JObject, positions: [!Vector3 {x: 20, y: 0, z: 28}], rotations: [90]}
    - !Item {name: HollowBox, positions: [!Vector3 {x: 20, y: 0, z: 5}], rotations: [0]}
    - !Item {name: GoodGoal, positions: [!Vector3 {x: 20, y: 0, z: 20}]}
    - !Item {name: GoodGoalBounce, positions: [!Vector3 {x: 20, y: 0, z: 15}], rotations: [90]}
    - !Item {name: GoodGoalMulti, positions: [!Vector3 {x: 5, y: 0, z: 15}]}
    - !Item {name: GoodGoalMultiBounce, positions: [!Vector3 {x: 35, y: 0, z: 15}], rotations: [0]}
    - !Item {name: BadGoal, positions: [!Vector3 {x: 15, y: 0, z: 38}]}
    - !Item {name: BadGoalBounce, positions: [!Vector3 {x: 25, y: 0, z: 38}], rotations: [270]}
    - !Item {name: DeathZone, positions: [!Vector3 {x: 5, y: 0, z: 38}], sizes: [!Vector3 {x: 4, y: 0, z: 3}]}
    - !Item {name: HotZone, positions: [!Vector3 {x: 35, y: 0, z: 38}], sizes: [!Vector3 {x: 4, y: 0, z: 3}]}
