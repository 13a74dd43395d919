id: robot_1031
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
          type: FixedBrick
          orientation: 270
          params:
            blue: 1
            green: 0
            red: 0
          children:
            1:
              id: '4'
              type: FixedBrick
              orientation: 0
              params:
                blue: 1
                green: 0
                red: 0
              children:
                2:
                  id: '5'
                  type: FixedBrick
                  orientation: 0
                  params:
                    blue: 1
                    green: 0
                    red: 0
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
                          id: '9'
                          type: ActiveHinge
                          orientation: 0
                          params:
                            blue: 0.58
                            green: 0.08
                            red: 1
                          children:
                            1:
                              id: '10'
                              type: ActiveHinge
                              orientation: 90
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
                                                    2:
                                                      id: '17'
                                                      type: ActiveHinge
                                                      orientation: 90
                                                      params:
                                                        blue: 0
                                                        green: 0
                                                        red: 0.7
                                                      children:
                                                        1:
                                                          id: '18'
                                                          type: FixedBrick
                                                          orientation: 270
                                                          params:
                                                            blue: 1
                                                            green: 0
                                                            red: 0
                                                          children:
                                                            2:
                                                              id: 18s2
                                                              type: TouchSensor
                                                              orientation: 0
                                                              params:
                                                                blue: 0.7
                                                                green: 0.7
                                                                red: 0.7
                                                            3:
                                                              id: 18s3
                                                              type: TouchSensor
                                                              orientation: 0
                                                              params:
                                                                blue: 0.7
                                                                green: 0.7
                                                                red: 0.7
                                    2:
                                      id: '12'
                                      type: ActiveHinge
                                      orientation: 90
                                      params:
                                        blue: 0
                                        green: 0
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
                            3:
                              id: 8s3
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
                    2:
                      id: '6'
                      type: ActiveHinge
                      orientation: 90
                      params:
                        blue: 0
                        green: 0
                        red: 0.7
            2:
              id: 3s2
              type: TouchSensor
              orientation: 0
              params:
                blue: 0.7
                green: 0.7
                red: 0.7
            3:
              id: 3s3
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
      layer: input
      part_id: 3s2
      type: Input
    node3:
      id: node3
      layer: input
      part_id: 3s3
      type: Input
    node4:
      id: node4
      layer: output
      part_id: '6'
      type: Oscillator
    node5:
      id: node5
      layer: input
      part_id: 8s3
      type: Input
    node6:
      id: node6
      layer: output
      part_id: '9'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '10'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '12'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '13'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '14'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '17'
      type: Oscillator
    node12:
      id: node12
      layer: input
      part_id: 18s2
      type: Input
    node13:
      id: node13
      layer: input
      part_id: 18s3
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
    src: node2
    weight: 0.9136871265163345
  - dst: node1
    src: node3
    weight: 0.8390170992308787
  - dst: node4
    src: node2
    weight: 1
  - dst: node1
    src: node5
    weight: 0.054193181569955895
  - dst: node1
    src: node1
    weight: -0.12158031301284433
  - dst: node6
    src: node5
    weight: 0.42072537217200967
  - dst: node7
    src: node5
    weight: 0.428381074663867
  - dst: node7
    src: node2
    weight: 1
  - dst: node8
    src: node2
    weight: -0.8376690233222324
  - dst: node9
    src: node2
    weight: 0.20924326651746883
  - dst: node10
    src: node2
    weight: 0.428381074663867
  - dst: node11
    src: node2
    weight: -0.8376690233222324
  - dst: node1
    src: node12
    weight: 0.206676292837213
  - dst: node1
    src: node13
    weight: -0.06569853660492125
  params:
    node1:
      amplitude: 3.921796107445922
      period: 4
      phase_offset: 3.8596378030743894
    node4:
      amplitude: 2.936576959584565
      period: 4
      phase_offset: 2.485802689696037
    node6:
      amplitude: 2.15546044034079
      period: 3.0125364576278146
      phase_offset: 2.4568337499648285
    node7:
      amplitude: 3.541291371653637
      period: 3.6525759099218567
      phase_offset: 2.7256310796224112
    node8:
      amplitude: 2.936576959584565
      period: 2.5292850929328123
      phase_offset: 2.485802689696037
    node9:
      amplitude: 2.15546044034079
      period: 3.0125364576278146
      phase_offset: 2.4568337499648285
    node10:
      amplitude: 3.541291371653637
      period: 3.6525759099218567
      phase_offset: 2.7256310796224112
    node11:
      amplitude: 2.936576959584565
      period: 2.5292850929328123
      phase_offset: 2.485802689696037
