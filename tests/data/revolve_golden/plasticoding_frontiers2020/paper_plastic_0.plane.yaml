id: robot_2001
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
          orientation: 0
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
              children:
                1:
                  id: '6'
                  type: ActiveHinge
                  orientation: 90
                  params:
                    blue: 0
                    green: 0
                    red: 0.7
                  children:
                    1:
                      id: '7'
                      type: ActiveHinge
                      orientation: 270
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
                              type: FixedBrick
                              orientation: 0
                              params:
                                blue: 1
                                green: 0
                                red: 0
                              children:
                                1:
                                  id: 9s1
                                  type: TouchSensor
                                  orientation: 0
                                  params:
                                    blue: 0.7
                                    green: 0.7
                                    red: 0.7
                                2:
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
                                      type: ActiveHinge
                                      orientation: 270
                                      params:
                                        blue: 0.58
                                        green: 0.08
                                        red: 1
                                      children:
                                        1:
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
                                              type: FixedBrick
                                              orientation: 0
                                              params:
                                                blue: 1
                                                green: 0
                                                red: 0
                                              children:
                                                2:
                                                  id: '15'
                                                  type: ActiveHinge
                                                  orientation: 90
                                                  params:
                                                    blue: 0
                                                    green: 0
                                                    red: 0.7
                                                3:
                                                  id: 14s3
                                                  type: TouchSensor
                                                  orientation: 0
                                                  params:
                                                    blue: 0.7
                                                    green: 0.7
                                                    red: 0.7
                                3:
                                  id: '10'
                                  type: ActiveHinge
                                  orientation: 90
                                  params:
                                    blue: 0
                                    green: 0
                                    red: 0.7
    2:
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
      part_id: '5'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '6'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '7'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '8'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '10'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '11'
      type: Oscillator
    node9:
      id: node9
      layer: input
      part_id: 9s1
      type: Input
    node10:
      id: node10
      layer: output
      part_id: '12'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '13'
      type: Oscillator
    node12:
      id: node12
      layer: input
      part_id: 14s3
      type: Input
    node13:
      id: node13
      layer: output
      part_id: '15'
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
    src: node9
    weight: -0.2346957183622176
  - dst: node2
    src: node9
    weight: 0.04869003877102318
  - dst: node3
    src: node9
    weight: -0.4244658422737364
  - dst: node4
    src: node9
    weight: -0.3893080089742613
  - dst: node5
    src: node9
    weight: 0.2436092759041404
  - dst: node6
    src: node9
    weight: -0.9949246139025589
  - dst: node7
    src: node9
    weight: -0.8325392053097684
  - dst: node8
    src: node9
    weight: -0.5907814836357606
  - dst: node10
    src: node9
    weight: 0.2436092759041404
  - dst: node11
    src: node9
    weight: -0.9949246139025589
  - dst: node1
    src: node1
    weight: 0.7602178128082062
  - dst: node1
    src: node12
    weight: -0.5863505933972903
  - dst: node13
    src: node12
    weight: -0.3893080089742613
  - dst: node13
    src: node9
    weight: 0.11172232935136561
  params:
    node1:
      amplitude: 10
      period: 9.497216315136466
      phase_offset: 1
    node2:
      amplitude: 5.324784431475568
      period: 10
      phase_offset: 5.69889634797123
    node3:
      amplitude: 8.65587603535544
      period: 2.1665694305689174
      phase_offset: 5.6410723373517735
    node4:
      amplitude: 6.930074560641174
      period: 8.931845637879656
      phase_offset: 5.804698728765306
    node5:
      amplitude: 8.594348220243234
      period: 6.009027794999018
      phase_offset: 6.340136589958501
    node6:
      amplitude: 4.968598073047754
      period: 10
      phase_offset: 4.510296876729198
    node7:
      amplitude: 9.233688244623554
      period: 2.078113062648928
      phase_offset: 3.060114225653742
    node8:
      amplitude: 6.930074560641174
      period: 8.931845637879656
      phase_offset: 5.804698728765306
    node10:
      amplitude: 8.594348220243234
      period: 6.009027794999018
      phase_offset: 6.6813706717212025
    node11:
      amplitude: 2.4946545752722473
      period: 8.812008254450241
      phase_offset: 4.510296876729198
    node13:
      amplitude: 10
      period: 8.931845637879656
      phase_offset: 3.4160601564263944
