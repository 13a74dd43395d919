id: robot_1002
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
                                                  orientation: 0
                                                  params:
                                                    blue: 0.58
                                                    green: 0.08
                                                    red: 1
                                                  children:
                                                    1:
                                                      id: '15'
                                                      type: ActiveHinge
                                                      orientation: 90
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
                                                                      orientation: 270
                                                                      params:
                                                                        blue: 0.58
                                                                        green: 0.08
                                                                        red: 1
                                                                      children:
                                                                        1:
                                                                          id: '20'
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
    node10:
      id: node10
      layer: output
      part_id: '10'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '11'
      type: Oscillator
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
      layer: output
      part_id: '14'
      type: Oscillator
    node15:
      id: node15
      layer: output
      part_id: '15'
      type: Oscillator
    node16:
      id: node16
      layer: output
      part_id: '16'
      type: Oscillator
    node17:
      id: node17
      layer: output
      part_id: '17'
      type: Oscillator
    node18:
      id: node18
      layer: output
      part_id: '18'
      type: Oscillator
    node19:
      id: node19
      layer: output
      part_id: '19'
      type: Oscillator
    node20:
      id: node20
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
  - dst: node1
    src: node2
    weight: 1
  - dst: node3
    src: node2
    weight: 0.20000247258665715
  - dst: node4
    src: node2
    weight: 0.3843096339073937
  - dst: node5
    src: node2
    weight: 0.7738775515823306
  - dst: node5
    src: node5
    weight: -0.767721897925481
  - dst: node6
    src: node2
    weight: 0.5381302009518767
  - dst: node6
    src: node6
    weight: 0.9839942844309215
  - dst: node1
    src: node1
    weight: -0.22515913591038483
  - dst: node7
    src: node2
    weight: 0.7738775515823306
  - dst: node7
    src: node7
    weight: -0.767721897925481
  - dst: node8
    src: node2
    weight: 0.5381302009518767
  - dst: node8
    src: node8
    weight: 0.9839942844309215
  - dst: node9
    src: node2
    weight: 0.9379929533957778
  - dst: node3
    src: node3
    weight: -0.767721897925481
  - dst: node10
    src: node2
    weight: 1
  - dst: node10
    src: node10
    weight: 0.9839942844309215
  - dst: node11
    src: node2
    weight: 0.9379929533957778
  - dst: node12
    src: node2
    weight: 0.9379929533957778
  - dst: node13
    src: node2
    weight: 0.7738775515823306
  - dst: node13
    src: node13
    weight: -0.767721897925481
  - dst: node14
    src: node2
    weight: 0.5381302009518767
  - dst: node14
    src: node14
    weight: 0.9839942844309215
  - dst: node15
    src: node2
    weight: 0.20000247258665715
  - dst: node16
    src: node2
    weight: 0.3843096339073937
  - dst: node17
    src: node2
    weight: 0.20000247258665715
  - dst: node18
    src: node2
    weight: 0.3843096339073937
  - dst: node19
    src: node2
    weight: 0.7738775515823306
  - dst: node19
    src: node19
    weight: -0.767721897925481
  - dst: node20
    src: node2
    weight: 0.5381302009518767
  - dst: node20
    src: node20
    weight: 0.9839942844309215
  params:
    node1:
      amplitude: 2.068120139555659
      period: 7.2305812142332275
      phase_offset: 1.2308266081176755
    node3:
      amplitude: 7.202946835967984
      period: 2.8122567132554614
      phase_offset: 4.260741901914895
    node4:
      amplitude: 9.931222393803814
      period: 8.118185504671215
      phase_offset: 1.876853995067212
    node5:
      amplitude: 8.628408899325064
      period: 5.700546679995861
      phase_offset: 5.342773289447635
    node6:
      amplitude: 3.4251855734219205
      period: 9.324494683137496
      phase_offset: 7.760332500321853
    node7:
      amplitude: 8.628408899325064
      period: 5.700546679995861
      phase_offset: 5.342773289447635
    node8:
      amplitude: 3.4251855734219205
      period: 9.324494683137496
      phase_offset: 7.760332500321853
    node9:
      amplitude: 5.953294415881213
      period: 8.571191097654253
      phase_offset: 7.454816643828012
    node10:
      amplitude: 2.1194272279361166
      period: 8.569838437438758
      phase_offset: 7.760332500321853
    node11:
      amplitude: 5.944264928796441
      period: 8.571191097654253
      phase_offset: 7.454816643828012
    node12:
      amplitude: 5.953294415881213
      period: 8.571191097654253
      phase_offset: 7.454816643828012
    node13:
      amplitude: 8.628408899325064
      period: 5.700546679995861
      phase_offset: 5.342773289447635
    node14:
      amplitude: 3.4251855734219205
      period: 9.324494683137496
      phase_offset: 7.760332500321853
    node15:
      amplitude: 4.17592459098554
      period: 4.3215692046529375
      phase_offset: 6.207196443253571
    node16:
      amplitude: 9.931222393803814
      period: 8.118185504671215
      phase_offset: 1.876853995067212
    node17:
      amplitude: 4.17592459098554
      period: 4.3215692046529375
      phase_offset: 6.207196443253571
    node18:
      amplitude: 9.931222393803814
      period: 8.118185504671215
      phase_offset: 1.876853995067212
    node19:
      amplitude: 8.628408899325064
      period: 5.700546679995861
      phase_offset: 5.342773289447635
    node20:
      amplitude: 3.4251855734219205
      period: 9.324494683137496
      phase_offset: 7.760332500321853
