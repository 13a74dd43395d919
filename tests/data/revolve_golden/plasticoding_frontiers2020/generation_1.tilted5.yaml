id: robot_3001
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
      id: '4'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
    1:
      id: '2'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
      children:
        1:
          id: '6'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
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
                  id: '10'
                  type: ActiveHinge
                  orientation: 270
                  params:
                    blue: 0.58
                    green: 0.08
                    red: 1
                  children:
                    1:
                      id: '11'
                      type: ActiveHinge
                      orientation: 90
                      params:
                        blue: 0
                        green: 0
                        red: 0.7
                      children:
                        1:
                          id: '12'
                          type: FixedBrick
                          orientation: 270
                          params:
                            blue: 1
                            green: 0
                            red: 0
                          children:
                            3:
                              id: '13'
                              type: ActiveHinge
                              orientation: 0
                              params:
                                blue: 0.58
                                green: 0.08
                                red: 1
                              children:
                                1:
                                  id: '14'
                                  type: ActiveHinge
                                  orientation: 90
                                  params:
                                    blue: 0
                                    green: 0
                                    red: 0.7
                                  children:
                                    1:
                                      id: '15'
                                      type: FixedBrick
                                      orientation: 270
                                      params:
                                        blue: 1
                                        green: 0
                                        red: 0
            2:
              id: 6s2
              type: TouchSensor
              orientation: 0
              params:
                blue: 0.7
                green: 0.7
                red: 0.7
            3:
              id: '7'
              type: ActiveHinge
              orientation: 90
              params:
                blue: 0
                green: 0
                red: 0.7
              children:
                1:
                  id: '9'
                  type: FixedBrick
                  orientation: 270
                  params:
                    blue: 1
                    green: 0
                    red: 0
    2:
      id: 1s2
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    3:
      id: '3'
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
      layer: input
      part_id: 1s2
      type: Input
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
      part_id: '7'
      type: Oscillator
    node7:
      id: node7
      layer: input
      part_id: 6s2
      type: Input
    node8:
      id: node8
      layer: output
      part_id: '8'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '10'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '11'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '13'
      type: Oscillator
    node12:
      id: node12
      layer: output
      part_id: '14'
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
    src: node2
    weight: -1
  - dst: node3
    src: node2
    weight: -0.8144848719696489
  - dst: node4
    src: node2
    weight: -0.5995830448525103
  - dst: node5
    src: node2
    weight: -0.8978280270517047
  - dst: node4
    src: node4
    weight: 0.8077509026442873
  - dst: node6
    src: node2
    weight: -0.96741704846226
  - dst: node1
    src: node7
    weight: -0.34789507514087536
  - dst: node1
    src: node1
    weight: 0.7384263228610002
  - dst: node8
    src: node2
    weight: -0.1311174210022319
  - dst: node9
    src: node2
    weight: -1
  - dst: node10
    src: node2
    weight: -0.1311174210022319
  - dst: node11
    src: node2
    weight: -0.8978280270517047
  - dst: node12
    src: node2
    weight: -0.1311174210022319
  params:
    node1:
      amplitude: 10
      period: 1
      phase_offset: 1.141844669284419
    node3:
      amplitude: 5.173244073515092
      period: 7.219831554580304
      phase_offset: 5.868282552455767
    node4:
      amplitude: 3.7902406461796856
      period: 1.7157498118593797
      phase_offset: 1.141844669284419
    node5:
      amplitude: 10
      period: 7.528595254177798
      phase_offset: 2.066859333234615
    node6:
      amplitude: 8.730426054082741
      period: 9.332722782517108
      phase_offset: 7.229592743670436
    node8:
      amplitude: 1.2713977237110201
      period: 5.516197339968202
      phase_offset: 9.715343687639859
    node9:
      amplitude: 7.635454345927165
      period: 8.253191113904135
      phase_offset: 8.84008450169479
    node10:
      amplitude: 1.2713977237110201
      period: 5.516197339968202
      phase_offset: 9.715343687639859
    node11:
      amplitude: 8.767993806806675
      period: 7.528595254177798
      phase_offset: 2.066859333234615
    node12:
      amplitude: 1.2713977237110201
      period: 5.516197339968202
      phase_offset: 9.715343687639859
