id: robot_2015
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
      id: '2'
      type: ActiveHinge
      orientation: 90
      params:
        blue: 0
        green: 0
        red: 0.7
      children:
        1:
          id: '4'
          type: ActiveHinge
          orientation: 270
          params:
            blue: 0.58
            green: 0.08
            red: 1
          children:
            1:
              id: '5'
              type: FixedBrick
              orientation: 0
              params:
                blue: 1
                green: 0
                red: 0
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
                                  type: FixedBrick
                                  orientation: 270
                                  params:
                                    blue: 1
                                    green: 0
                                    red: 0
                                  children:
                                    1:
                                      id: 11s1
                                      type: TouchSensor
                                      orientation: 0
                                      params:
                                        blue: 0.7
                                        green: 0.7
                                        red: 0.7
                                    2:
                                      id: 11s2
                                      type: TouchSensor
                                      orientation: 0
                                      params:
                                        blue: 0.7
                                        green: 0.7
                                        red: 0.7
                2:
                  id: 5s2
                  type: TouchSensor
                  orientation: 0
                  params:
                    blue: 0.7
                    green: 0.7
                    red: 0.7
                3:
                  id: '10'
                  type: ActiveHinge
                  orientation: 0
                  params:
                    blue: 0.58
                    green: 0.08
                    red: 1
    3:
      id: '3'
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
      layer: input
      part_id: 5s2
      type: Input
    node5:
      id: node5
      layer: output
      part_id: '6'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '7'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '8'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '9'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '10'
      type: Oscillator
    node10:
      id: node10
      layer: input
      part_id: 11s1
      type: Input
    node11:
      id: node11
      layer: input
      part_id: 11s2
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
    weight: -1
  - dst: node2
    src: node4
    weight: -0.23711353581136185
  - dst: node3
    src: node4
    weight: -1
  - dst: node5
    src: node4
    weight: 0.7676841153763427
  - dst: node1
    src: node1
    weight: -0.6771964767687044
  - dst: node6
    src: node4
    weight: -0.8965798192432015
  - dst: node7
    src: node4
    weight: -0.29842839922828146
  - dst: node8
    src: node4
    weight: -0.805667415282868
  - dst: node9
    src: node4
    weight: -0.23711353581136185
  - dst: node1
    src: node10
    weight: -1
  - dst: node1
    src: node11
    weight: -0.6688563676328938
  params:
    node1:
      amplitude: 9.668132665509031
      period: 3.958359647129991
      phase_offset: 9.535874223356116
    node2:
      amplitude: 8.58889144355847
      period: 7.108889635453834
      phase_offset: 2.8234307466603408
    node3:
      amplitude: 3.709815577220824
      period: 7.125309102451034
      phase_offset: 5.441192146431031
    node5:
      amplitude: 2.7266620318966597
      period: 7.827733605550434
      phase_offset: 3.4484113252158033
    node6:
      amplitude: 2.0842081796907443
      period: 4.941073952351545
      phase_offset: 6.944283576695779
    node7:
      amplitude: 4.452689403682541
      period: 2.784704209192563
      phase_offset: 4.063554293760625
    node8:
      amplitude: 7.15333129594356
      period: 6.925893541391651
      phase_offset: 2.614902808255798
    node9:
      amplitude: 8.58889144355847
      period: 7.108889635453834
      phase_offset: 3.1168787261641735
