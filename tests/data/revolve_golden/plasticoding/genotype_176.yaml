id: robot_176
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
      id: '5'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
    1:
      id: '2'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
    2:
      id: '4'
      type: ActiveHinge
      orientation: 90
      params:
        blue: 0
        green: 0
        red: 0.7
      children:
        1:
          id: '6'
          type: ActiveHinge
          orientation: 0
          params:
            blue: 0
            green: 0
            red: 0.7
          children:
            1:
              id: '7'
              type: FixedBrick
              orientation: 270
              params:
                blue: 1
                green: 0
                red: 0
              children:
                1:
                  id: 7s1
                  type: TouchSensor
                  orientation: 0
                  params:
                    blue: 0.7
                    green: 0.7
                    red: 0.7
                2:
                  id: '8'
                  type: ActiveHinge
                  orientation: 90
                  params:
                    blue: 0
                    green: 0
                    red: 0.7
                  children:
                    1:
                      id: '9'
                      type: ActiveHinge
                      orientation: 0
                      params:
                        blue: 0
                        green: 0
                        red: 0.7
                      children:
                        1:
                          id: '11'
                          type: ActiveHinge
                          orientation: 0
                          params:
                            blue: 0
                            green: 0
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
    3:
      id: '3'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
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
      part_id: '4'
      type: Oscillator
    node3:
      id: node3
      layer: output
      part_id: '6'
      type: Oscillator
    node4:
      id: node4
      layer: input
      part_id: 7s1
      type: Input
    node5:
      id: node5
      layer: output
      part_id: '8'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '9'
      type: Oscillator
    node7:
      id: node7
      layer: input
      part_id: 10s1
      type: Input
    node8:
      id: node8
      layer: output
      part_id: '11'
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
  connections:
  - dst: node1
    src: node4
    weight: -0.571851
  - dst: node2
    src: node4
    weight: -0.233663
  - dst: node3
    src: node4
    weight: 0.780739
  - dst: node5
    src: node4
    weight: -0.45175
  - dst: node6
    src: node4
    weight: 0.39537
  - dst: node6
    src: node6
    weight: -0.991706
  - dst: node1
    src: node1
    weight: 0.416317
  - dst: node1
    src: node7
    weight: 0.780739
  - dst: node8
    src: node4
    weight: 0.39537
  - dst: node8
    src: node8
    weight: -0.991706
  params:
    node1:
      amplitude: 1.3870600000000002
      period: 1.8021470000000002
      phase_offset: 3.657488
    node2:
      amplitude: 4.458984
      period: 1.4241489999999999
      phase_offset: 3.291942
    node3:
      amplitude: 4.458984
      period: 2.985587
      phase_offset: 2.24012
    node5:
      amplitude: 6.574293
      period: 2.03482
      phase_offset: 7.950968
    node6:
      amplitude: 8.139162
      period: 5.811625
      phase_offset: 3.816685
    node8:
      amplitude: 8.139162
      period: 5.811625
      phase_offset: 3.816685
