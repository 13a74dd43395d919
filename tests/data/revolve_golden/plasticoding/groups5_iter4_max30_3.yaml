id: robot_1019
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    3:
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
          children:
            1:
              id: '4'
              type: ActiveHinge
              orientation: 90
              params:
                blue: 0
                green: 0
                red: 0.7
              children:
                1:
                  id: '5'
                  type: ActiveHinge
                  orientation: 270
                  params:
                    blue: 0.58
                    green: 0.08
                    red: 1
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
      part_id: '4'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '5'
      type: Oscillator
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
  params:
    node1:
      amplitude: 9.636703585123175
      period: 8.331529548015318
      phase_offset: 5.854803146654542
    node2:
      amplitude: 9.809141186140963
      period: 4.271127218677438
      phase_offset: 1
    node3:
      amplitude: 2.2424484073396194
      period: 7.867191796727424
      phase_offset: 7.086230477089639
    node4:
      amplitude: 9.809141186140963
      period: 4.271127218677438
      phase_offset: 1.0427953379349875
