id: robot_2004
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
      id: '5'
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
              type: ActiveHinge
              orientation: 0
              params:
                blue: 0
                green: 0
                red: 0.7
              children:
                1:
                  id: '8'
                  type: FixedBrick
                  orientation: 270
                  params:
                    blue: 1
                    green: 0
                    red: 0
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
                          type: ActiveHinge
                          orientation: 0
                          params:
                            blue: 0
                            green: 0
                            red: 0.7
                    2:
                      id: '9'
                      type: ActiveHinge
                      orientation: 0
                      params:
                        blue: 0.58
                        green: 0.08
                        red: 1
                    3:
                      id: '10'
                      type: ActiveHinge
                      orientation: 90
                      params:
                        blue: 0
                        green: 0
                        red: 0.7
    2:
      id: 1s2
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    3:
      id: '2'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
      children:
        2:
          id: '3'
          type: ActiveHinge
          orientation: 90
          params:
            blue: 0
            green: 0
            red: 0.7
        3:
          id: '4'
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
      part_id: 1s2
      type: Input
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
      part_id: '9'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '10'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '11'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '12'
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
    weight: -0.14939727516004808
  - dst: node3
    src: node1
    weight: -0.30288042882503396
  - dst: node4
    src: node1
    weight: -0.9896249774587049
  - dst: node5
    src: node1
    weight: -0.2040061774549946
  - dst: node6
    src: node1
    weight: -0.14939727516004808
  - dst: node7
    src: node1
    weight: 0.779296253207701
  - dst: node8
    src: node1
    weight: -0.2040061774549946
  - dst: node9
    src: node1
    weight: -0.9896249774587049
  - dst: node10
    src: node1
    weight: -0.2040061774549946
  params:
    node2:
      amplitude: 8.18291809511674
      period: 1
      phase_offset: 9.04767674967866
    node3:
      amplitude: 4.3150241627117065
      period: 2.5118342229314985
      phase_offset: 4.356606906787125
    node4:
      amplitude: 8.327487054232604
      period: 7.870078191019735
      phase_offset: 4.599239404393989
    node5:
      amplitude: 5.610417566521223
      period: 4.317472697514519
      phase_offset: 4.454721323726691
    node6:
      amplitude: 5.2221159349485475
      period: 4.117310922356902
      phase_offset: 8.66585637736674
    node7:
      amplitude: 5.76963908080658
      period: 6.107247348071399
      phase_offset: 1.8278862947224344
    node8:
      amplitude: 5.610417566521223
      period: 4.317472697514519
      phase_offset: 4.454721323726691
    node9:
      amplitude: 8.327487054232604
      period: 7.870078191019735
      phase_offset: 4.599239404393989
    node10:
      amplitude: 5.610417566521223
      period: 4.317472697514519
      phase_offset: 4.454721323726691
