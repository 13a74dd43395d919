id: robot_2017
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
      type: ActiveHinge
      orientation: 90
      params:
        blue: 0
        green: 0
        red: 0.7
    1:
      id: '3'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
    2:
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
                  type: FixedBrick
                  orientation: 0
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
                        2:
                          id: '10'
                          type: FixedBrick
                          orientation: 0
                          params:
                            blue: 1
                            green: 0
                            red: 0
                          children:
                            1:
                              id: '11'
                              type: FixedBrick
                              orientation: 0
                              params:
                                blue: 1
                                green: 0
                                red: 0
                              children:
                                1:
                                  id: '12'
                                  type: ActiveHinge
                                  orientation: 0
                                  params:
                                    blue: 0.58
                                    green: 0.08
                                    red: 1
                                3:
                                  id: '13'
                                  type: ActiveHinge
                                  orientation: 90
                                  params:
                                    blue: 0
                                    green: 0
                                    red: 0.7
                                  children:
                                    1:
                                      id: '14'
                                      type: FixedBrick
                                      orientation: 270
                                      params:
                                        blue: 1
                                        green: 0
                                        red: 0
                                      children:
                                        1:
                                          id: '15'
                                          type: FixedBrick
                                          orientation: 0
                                          params:
                                            blue: 1
                                            green: 0
                                            red: 0
                                          children:
                                            2:
                                              id: '16'
                                              type: FixedBrick
                                              orientation: 0
                                              params:
                                                blue: 1
                                                green: 0
                                                red: 0
                                              children:
                                                1:
                                                  id: '17'
                                                  type: ActiveHinge
                                                  orientation: 0
                                                  params:
                                                    blue: 0.58
                                                    green: 0.08
                                                    red: 1
                                                  children:
                                                    1:
                                                      id: '18'
                                                      type: ActiveHinge
                                                      orientation: 0
                                                      params:
                                                        blue: 0.58
                                                        green: 0.08
                                                        red: 1
                                                      children:
                                                        1:
                                                          id: '19'
                                                          type: ActiveHinge
                                                          orientation: 90
                                                          params:
                                                            blue: 0
                                                            green: 0
                                                            red: 0.7
                                                          children:
                                                            1:
                                                              id: '20'
                                                              type: ActiveHinge
                                                              orientation: 270
                                                              params:
                                                                blue: 0.58
                                                                green: 0.08
                                                                red: 1
                                        2:
                                          id: 14s2
                                          type: TouchSensor
                                          orientation: 0
                                          params:
                                            blue: 0.7
                                            green: 0.7
                                            red: 0.7
                                        3:
                                          id: 14s3
                                          type: TouchSensor
                                          orientation: 0
                                          params:
                                            blue: 0.7
                                            green: 0.7
                                            red: 0.7
                            2:
                              id: 10s2
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
                            3:
                              id: 10s3
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
                        3:
                          id: 8s3
                          type: TouchSensor
                          orientation: 0
                          params:
                            blue: 0.7
                            green: 0.7
                            red: 0.7
                    3:
                      id: '9'
                      type: ActiveHinge
                      orientation: 90
                      params:
                        blue: 0
                        green: 0
                        red: 0.7
    3:
      id: 1s3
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
      layer: input
      part_id: 1s3
      type: Input
    node2:
      id: node2
      layer: output
      part_id: '2'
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
    node5:
      id: node5
      layer: output
      part_id: '6'
      type: Oscillator
    node6:
      id: node6
      layer: input
      part_id: 7s1
      type: Input
    node7:
      id: node7
      layer: input
      part_id: 8s3
      type: Input
    node8:
      id: node8
      layer: output
      part_id: '9'
      type: Oscillator
    node9:
      id: node9
      layer: input
      part_id: 10s3
      type: Input
    node10:
      id: node10
      layer: input
      part_id: 8s1
      type: Input
    node11:
      id: node11
      layer: input
      part_id: 10s2
      type: Input
    node12:
      id: node12
      layer: output
      part_id: '12'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '13'
      type: Oscillator
    node14:
      id: node14
      layer: input
      part_id: 14s3
      type: Input
    node15:
      id: node15
      layer: input
      part_id: 14s2
      type: Input
    node16:
      id: node16
      layer: output
      part_id: '17'
      type: Oscillator
    node17:
      id: node17
      layer: output
      part_id: '18'
      type: Oscillator
    node18:
      id: node18
      layer: output
      part_id: '19'
      type: Oscillator
    node19:
      id: node19
      layer: output
      part_id: '20'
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
    weight: -1
  - dst: node2
    src: node2
    weight: -0.20705671001830228
  - dst: node3
    src: node1
    weight: -1
  - dst: node4
    src: node1
    weight: 0.47458509850479413
  - dst: node5
    src: node1
    weight: -0.8232400906619899
  - dst: node3
    src: node3
    weight: -0.8017717838331568
  - dst: node3
    src: node6
    weight: -1
  - dst: node3
    src: node7
    weight: -0.6148316775849958
  - dst: node8
    src: node7
    weight: 0.810200304997239
  - dst: node3
    src: node9
    weight: -0.2509076797457366
  - dst: node3
    src: node10
    weight: 0.8618659015588228
  - dst: node2
    src: node7
    weight: 0.10808553238217777
  - dst: node2
    src: node11
    weight: 0.6951127412446771
  - dst: node4
    src: node11
    weight: -0.6565579789835618
  - dst: node12
    src: node7
    weight: 0.09970012589416255
  - dst: node13
    src: node1
    weight: 0.47458509850479413
  - dst: node3
    src: node14
    weight: -0.2509076797457366
  - dst: node2
    src: node15
    weight: 0.6951127412446771
  - dst: node4
    src: node15
    weight: -0.6565579789835618
  - dst: node16
    src: node7
    weight: 0.09970012589416255
  - dst: node17
    src: node7
    weight: 0.3332255336175476
  - dst: node18
    src: node7
    weight: -0.9545813028822614
  - dst: node8
    src: node8
    weight: -0.8017717838331568
  - dst: node19
    src: node6
    weight: -0.8232400906619899
  - dst: node2
    src: node6
    weight: -0.6306381558726074
  - dst: node4
    src: node6
    weight: -0.6565579789835618
  - dst: node8
    src: node6
    weight: -0.989674269236863
  - dst: node19
    src: node1
    weight: -0.025051820018126003
  params:
    node2:
      amplitude: 9.503609824727894
      period: 10
      phase_offset: 2.2567078900536677
    node3:
      amplitude: 10
      period: 10
      phase_offset: 1
    node4:
      amplitude: 6.416768555939216
      period: 5.190524539811371
      phase_offset: 9.223624969104787
    node5:
      amplitude: 2.121173155820143
      period: 9.089153573178784
      phase_offset: 6.025185260891239
    node8:
      amplitude: 2.087956428764147
      period: 8.843114123135905
      phase_offset: 2.5143979593134484
    node12:
      amplitude: 8.258637783098408
      period: 9.065106322829875
      phase_offset: 2.5692656663974898
    node13:
      amplitude: 6.416768555939216
      period: 5.190524539811371
      phase_offset: 9.223624969104787
    node16:
      amplitude: 7.67574657185487
      period: 9.065106322829875
      phase_offset: 2.5692656663974898
    node17:
      amplitude: 7.161856895314669
      period: 8.949648957862255
      phase_offset: 4.533546876604525
    node18:
      amplitude: 3.0695056584179605
      period: 3.6692288321731716
      phase_offset: 3.3264654052769984
    node19:
      amplitude: 9.985605038277875
      period: 9.089153573178784
      phase_offset: 6.025185260891239
