id: robot_1017
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    0:
      id: '9'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
    1:
      id: '2'
      type: ActiveHinge
      orientation: 90
      params:
        blue: 0
        green: 0
        red: 0.7
      children:
        1:
          id: '3'
          type: ActiveHinge
          orientation: 270
          params:
            blue: 0.58
            green: 0.08
            red: 1
    2:
      id: '4'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
      children:
        1:
          id: '5'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
        3:
          id: '6'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            1:
              id: 6s1
              type: TouchSensor
              orientation: 0
              params:
                blue: 0.7
                green: 0.7
                red: 0.7
            2:
              id: '7'
              type: ActiveHinge
              orientation: 90
              params:
                blue: 0
                green: 0
                red: 0.7
    3:
      id: '8'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
      children:
        1:
          id: 8s1
          type: TouchSensor
          orientation: 0
          params:
            blue: 0.7
            green: 0.7
            red: 0.7
        3:
          id: '10'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            1:
              id: 10s1
              type: TouchSensor
              orientation: 0
              params:
                blue: 0.7
                green: 0.7
                red: 0.7
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: output
      part_id: '2'
      type: Oscillator
    node2:
      id: node2
      layer: output
      part_id: '3'
      type: Oscillator
    node3:
      id: node3
      layer: output
      part_id: '7'
      type: Oscillator
    node4:
      id: node4
      layer: input
      part_id: 6s1
      type: Input
    node5:
      id: node5
      layer: input
      part_id: 8s1
      type: Input
    node6:
      id: node6
      layer: input
      part_id: 10s1
      type: Input
    node-core1:
      id: node-core1
      layer: input
      part_id: '1'
      type: Input
    node-core2:
      id: node-core2
      layer: input
      part_id: '1'
      type: Input
    node-core3:
      id: node-core3
      layer: input
      part_id: '1'
      type: Input
    node-core4:
      id: node-core4
      layer: input
      part_id: '1'
      type: Input
    node-core5:
      id: node-core5
      layer: input
      part_id: '1'
      type: Input
    node-core6:
      id: node-core6
      layer: input
      part_id: '1'
      type: Input
  connections:
  - dst: node1
    src: node4
    weight: 1
  - dst: node2
    src: node4
    weight: 0.29429542387995844
  - dst: node3
    src: node4
    weight: 0.42428027444768635
  - dst: node1
    src: node1
    weight: -0.5946108823496845
  - dst: node1
    src: node5
    weight: 0.811501499406627
  - dst: node1
    src: node6
    weight: -0.21359350468568028
  params:
    node1:
      amplitude: 4.159328690293836
      period: 6.617469730358251
      phase_offset: 10
    node2:
      amplitude: 1.811739773422675
      period: 5.214403547085372
      phase_offset: 9.374721658265964
    node3:
      amplitude: 9.759772920745329
      period: 3.4280864166034233
      phase_offset: 5.1243109818383346
