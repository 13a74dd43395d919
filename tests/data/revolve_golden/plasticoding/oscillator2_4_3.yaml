id: robot_1034
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    1:
      id: 1s1
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    3:
      id: '2'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
      children:
        1:
          id: '3'
          type: ActiveHinge
          orientation: 0
          params:
            blue: 0.58
            green: 0.08
            red: 1
          children:
            1:
              id: '4'
              type: ActiveHinge
              orientation: 0
              params:
                blue: 0.58
                green: 0.08
                red: 1
              children:
                1:
                  id: '5'
                  type: ActiveHinge
                  orientation: 0
                  params:
                    blue: 0.58
                    green: 0.08
                    red: 1
                  children:
                    1:
                      id: '6'
                      type: ActiveHinge
                      orientation: 0
                      params:
                        blue: 0.58
                        green: 0.08
                        red: 1
                      children:
                        1:
                          id: '7'
                          type: ActiveHinge
                          orientation: 0
                          params:
                            blue: 0.58
                            green: 0.08
                            red: 1
                          children:
                            1:
                              id: '8'
                              type: ActiveHinge
                              orientation: 0
                              params:
                                blue: 0.58
                                green: 0.08
                                red: 1
                              children:
                                1:
                                  id: '9'
                                  type: ActiveHinge
                                  orientation: 0
                                  params:
                                    blue: 0.58
                                    green: 0.08
                                    red: 1
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: input
      part_id: 1s1
      type: Input
    node2:
      id: node2
      layer: output
      part_id: '2'
      type: Oscillator
    node3:
      id: node3
      layer: output
      part_id: '3'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '4'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '5'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '6'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '7'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '8'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '9'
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
  - dst: node2
    src: node1
    weight: 0.9587124906715672
  - dst: node3
    src: node1
    weight: -1
  - dst: node3
    src: node3
    weight: -0.01596295714351892
  - dst: node4
    src: node1
    weight: -0.19033749220968033
  - dst: node4
    src: node4
    weight: -0.01596295714351892
  - dst: node5
    src: node1
    weight: -0.13494542654845487
  - dst: node5
    src: node5
    weight: -0.7643241833318379
  - dst: node6
    src: node1
    weight: 0.9587124906715672
  - dst: node7
    src: node1
    weight: -0.015680859224849186
  - dst: node7
    src: node7
    weight: -0.7643241833318379
  - dst: node8
    src: node1
    weight: 0.9587124906715672
  - dst: node9
    src: node1
    weight: -0.015680859224849186
  params:
    node2:
      amplitude: 4
      period: 3.017674133269348
      phase_offset: 2.3336110808730792
    node3:
      amplitude: 3.6164428238403055
      period: 2
      phase_offset: 3.5290835398844957
    node4:
      amplitude: 3.796359526782029
      period: 2.382542342960618
      phase_offset: 3.2262779075845938
    node5:
      amplitude: 3.897870952612351
      period: 2.6188712531940257
      phase_offset: 2.1568423475042877
    node6:
      amplitude: 4
      period: 3.017674133269348
      phase_offset: 2.3336110808730792
    node7:
      amplitude: 4
      period: 2.5365088360820005
      phase_offset: 3.5290835398844957
    node8:
      amplitude: 4
      period: 3.017674133269348
      phase_offset: 2.3336110808730792
    node9:
      amplitude: 3.6164428238403055
      period: 2.5365088360820005
      phase_offset: 3.5290835398844957
