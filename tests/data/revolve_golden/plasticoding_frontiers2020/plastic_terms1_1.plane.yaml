id: robot_2024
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
          id: '3'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            3:
              id: 3s3
              type: TouchSensor
              orientation: 0
              params:
                blue: 0.7
                green: 0.7
                red: 0.7
    2:
      id: '4'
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
              orientation: 90
              params:
                blue: 0
                green: 0
                red: 0.7
              children:
                1:
                  id: '8'
                  type: ActiveHinge
                  orientation: 0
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
                          orientation: 0
                          params:
                            blue: 0.58
                            green: 0.08
                            red: 1
    3:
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
      part_id: 3s3
      type: Input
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
    src: node2
    weight: -1
  - dst: node1
    src: node1
    weight: 0.5815619299317418
  - dst: node3
    src: node2
    weight: 0.9443093732031043
  - dst: node4
    src: node2
    weight: -0.2815089647043272
  - dst: node5
    src: node2
    weight: 0.7881217465535595
  - dst: node6
    src: node2
    weight: -0.7112390938232249
  - dst: node7
    src: node2
    weight: 1
  - dst: node7
    src: node7
    weight: 0.5815619299317418
  - dst: node3
    src: node3
    weight: 0.5815619299317418
  - dst: node8
    src: node2
    weight: 0.25157625427591124
  - dst: node9
    src: node2
    weight: -0.5033135268954188
  - dst: node9
    src: node9
    weight: -0.6569539028337927
  - dst: node10
    src: node2
    weight: 1
  params:
    node1:
      amplitude: 10
      period: 1
      phase_offset: 5.483187330738222
    node3:
      amplitude: 9.745344691826944
      period: 8.565991411918214
      phase_offset: 1
    node4:
      amplitude: 3.1321424851757085
      period: 8.736054045350723
      phase_offset: 6.551112053480038
    node5:
      amplitude: 5.433036799610984
      period: 1.8346924772222608
      phase_offset: 2.4898453136017844
    node6:
      amplitude: 2.5053026323410794
      period: 3.349896641738786
      phase_offset: 5.621793326908538
    node7:
      amplitude: 9.307774815480235
      period: 4.000847405556143
      phase_offset: 4.503917909179733
    node8:
      amplitude: 9.745344691826944
      period: 8.565991411918214
      phase_offset: 7.434295261821011
    node9:
      amplitude: 4.826145738727526
      period: 3.618413559657775
      phase_offset: 6.914448009288722
    node10:
      amplitude: 4.826145738727526
      period: 3.618413559657775
      phase_offset: 6.914448009288722
