id: robot_1035
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    2:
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
            1:
              id: '5'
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
            3:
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
                  orientation: 0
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
                                          orientation: 0
                                          params:
                                            blue: 0
                                            green: 0
                                            red: 0.7
                                          children:
                                            1:
                                              id: '14'
                                              type: ActiveHinge
                                              orientation: 0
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
                                                  children:
                                                    1:
                                                      id: '16'
                                                      type: ActiveHinge
                                                      orientation: 0
                                                      params:
                                                        blue: 0
                                                        green: 0
                                                        red: 0.7
                                                      children:
                                                        1:
                                                          id: '17'
                                                          type: ActiveHinge
                                                          orientation: 0
                                                          params:
                                                            blue: 0
                                                            green: 0
                                                            red: 0.7
                                                          children:
                                                            1:
                                                              id: '18'
                                                              type: ActiveHinge
                                                              orientation: 0
                                                              params:
                                                                blue: 0
                                                                green: 0
                                                                red: 0.7
                                                              children:
                                                                1:
                                                                  id: '19'
                                                                  type: ActiveHinge
                                                                  orientation: 0
                                                                  params:
                                                                    blue: 0
                                                                    green: 0
                                                                    red: 0.7
                                                                  children:
                                                                    1:
                                                                      id: '20'
                                                                      type: ActiveHinge
                                                                      orientation: 0
                                                                      params:
                                                                        blue: 0
                                                                        green: 0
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
    node13:
      id: node13
      layer: output
      part_id: '15'
      type: Oscillator
    node14:
      id: node14
      layer: output
      part_id: '16'
      type: Oscillator
    node15:
      id: node15
      layer: output
      part_id: '17'
      type: Oscillator
    node16:
      id: node16
      layer: output
      part_id: '18'
      type: Oscillator
    node17:
      id: node17
      layer: output
      part_id: '19'
      type: Oscillator
    node18:
      id: node18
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
  params:
    node1:
      amplitude: 7.263229612825575
      period: 3.049802249890466
      phase_offset: 4.446101223396662
    node2:
      amplitude: 4.299855025660618
      period: 2.267539499726501
      phase_offset: 9.920005719110954
    node3:
      amplitude: 6.30977848626172
      period: 3.7947129124364816
      phase_offset: 6.992101494935573
    node4:
      amplitude: 7.8027446753444725
      period: 1.4284953353431118
      phase_offset: 3.528652596512778
    node5:
      amplitude: 5.984694116607514
      period: 3.5035115662725653
      phase_offset: 8.422017734053156
    node6:
      amplitude: 4.299855025660618
      period: 1.6975236311791395
      phase_offset: 10
    node7:
      amplitude: 7.8027446753444725
      period: 1.4284953353431118
      phase_offset: 3.528652596512778
    node8:
      amplitude: 5.984694116607514
      period: 2.9204634116835164
      phase_offset: 8.422017734053156
    node9:
      amplitude: 7.8027446753444725
      period: 1.4284953353431118
      phase_offset: 3.7671046833638755
    node10:
      amplitude: 5.984694116607514
      period: 3.4904792802308773
      phase_offset: 8.660469820904254
    node11:
      amplitude: 5.984694116607514
      period: 2.5523102144675582
      phase_offset: 9.295295811121576
    node12:
      amplitude: 5.984694116607514
      period: 2.9074311256418284
      phase_offset: 8.898921907755351
    node13:
      amplitude: 5.984694116607514
      period: 2.526245642384182
      phase_offset: 8.898921907755351
    node14:
      amplitude: 5.984694116607514
      period: 2.9204634116835164
      phase_offset: 8.660469820904254
    node15:
      amplitude: 7.8027446753444725
      period: 1.4284953353431118
      phase_offset: 3.7671046833638755
    node16:
      amplitude: 5.984694116607514
      period: 3.096261510931543
      phase_offset: 9.137373994606449
    node17:
      amplitude: 5.984694116607514
      period: 2.53927792842587
      phase_offset: 9.533747897972674
    node18:
      amplitude: 5.984694116607514
      period: 3.2886166088994746
      phase_offset: 8.660469820904254
