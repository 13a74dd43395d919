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
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
      children:
        1:
          id: 2s1
          type: TouchSensor
          orientation: 0
          params:
            blue: 0.7
            green: 0.7
            red: 0.7
        2:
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
                              id: '10'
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
                                  children:
                                    1:
                                      id: '12'
                                      type: ActiveHinge
                                      orientation: 0
                                      params:
                                        blue: 0
                                        green: 0
                                        red: 0.7
                                      children:
                                        1:
                                          id: '13'
                                          type: ActiveHinge
                                          orientation: 270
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
                                                  type: ActiveHinge
                                                  orientation: 0
                                                  params:
                                                    blue: 0
                                                    green: 0
                                                    red: 0.7
        3:
          id: '4'
          type: ActiveHinge
          orientation: 90
          params:
            blue: 0
            green: 0
            red: 0.7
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
      part_id: '3'
      type: Oscillator
    node2:
      id: node2
      layer: input
      part_id: 2s1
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
    node11:
      id: node11
      layer: output
      part_id: '12'
      type: Oscillator
    node12:
      id: node12
      layer: output
      part_id: '13'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '14'
      type: Oscillator
    node14:
      id: node14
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
    src: node2
    weight: -1
  - dst: node1
    src: node1
    weight: -0.7335997367246048
  - dst: node3
    src: node2
    weight: -1
  - dst: node4
    src: node2
    weight: 0.14595430060343495
  - dst: node4
    src: node4
    weight: 0.8197917562003798
  - dst: node5
    src: node2
    weight: -0.7940769891991823
  - dst: node6
    src: node2
    weight: 0.12948869909244398
  - dst: node6
    src: node6
    weight: 0.25937177382695054
  - dst: node7
    src: node2
    weight: 0.8429660451722152
  - dst: node3
    src: node3
    weight: -0.48806597645605576
  - dst: node8
    src: node2
    weight: 0.07905478834026503
  - dst: node9
    src: node2
    weight: 0.341879182221946
  - dst: node9
    src: node9
    weight: -0.9022337783537977
  - dst: node10
    src: node2
    weight: 0.737846467461829
  - dst: node11
    src: node2
    weight: -1
  - dst: node12
    src: node2
    weight: 0.12948869909244398
  - dst: node12
    src: node12
    weight: 0.25937177382695054
  - dst: node13
    src: node2
    weight: 0.8429660451722152
  - dst: node14
    src: node2
    weight: 0.8429660451722152
  params:
    node1:
      amplitude: 7.987555885547805
      period: 1
      phase_offset: 6.49203634978893
    node3:
      amplitude: 2.332173872835283
      period: 6.60406797925533
      phase_offset: 1.4654060402811366
    node4:
      amplitude: 5.448165672374973
      period: 3.4726639581523817
      phase_offset: 9.891353199212684
    node5:
      amplitude: 6.080913613159936
      period: 9.148579523786184
      phase_offset: 9.920821785586849
    node6:
      amplitude: 7.091468931816695
      period: 7.571837572789514
      phase_offset: 4.148564076973892
    node7:
      amplitude: 8.29221812748695
      period: 4.685835793359869
      phase_offset: 1.4004026803498912
    node8:
      amplitude: 8.003002291472948
      period: 9.958023292621554
      phase_offset: 4.482407199832849
    node9:
      amplitude: 9.804651706629725
      period: 3.194790141022316
      phase_offset: 8.190207034358792
    node10:
      amplitude: 8.049785600381494
      period: 5.243000366621658
      phase_offset: 7.386568099475244
    node11:
      amplitude: 2.332173872835283
      period: 6.60406797925533
      phase_offset: 1.4654060402811366
    node12:
      amplitude: 7.091468931816695
      period: 7.571837572789514
      phase_offset: 4.148564076973892
    node13:
      amplitude: 8.29221812748695
      period: 4.685835793359869
      phase_offset: 1.4004026803498912
    node14:
      amplitude: 8.29221812748695
      period: 4.685835793359869
      phase_offset: 1.4004026803498912
