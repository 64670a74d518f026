# Bouncing good and bad goals in a walled pen, lights blinking every 30 frames.
!ArenaConfig
arenas:
  0: !Arena
    t: 400
    blackouts: [-30]
    items:
    - !Item {name: Agent, positions: [!Vector3 {x: 5, y: 0, z: 5}], rotations: [45]}
    - !Item {name: GoodGoalBounce, positions: [!Vector3 {x: 20, y: 0, z: 20}], rotations: [30], sizes: [!Vector3 {x: 1.5, y: 1.5, z: 1.5}]}
    - !Item {name: BadGoalBounce, positions: [!Vector3 {x: 25, y: 0, z: 15}, !Vector3 {x: 15, y: 0, z: 25}], rotations: [200, 110]}
    - !Item {name: GoodGoalMultiBounce, positions: [!Vector3 {x: 30, y: 0, z: 30}], rotations: [270]}
    - !Item {name: Wall, positions: [!Vector3 {x: 20, y: 0, z: 10}], rotations: [0], sizes: [!Vector3 {x: 20, y: 1, z: 0.5}]}
