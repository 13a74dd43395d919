id: robot_2005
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
          id: '3'
          type: ActiveHinge
          orientation: 0
          params:
            blue: 0
            green: 0
            red: 0.7
          children:
            1:
              id: '4'
              type: FixedBrick
              orientation: 270
              params:
                blue: 1
                green: 0
                red: 0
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
                          type: FixedBrick
                          orientation: 270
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
                                              orientation: 90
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
                                            2:
                                              id: '12'
                                              type: FixedBrick
                                              orientation: 0
                                              params:
                                                blue: 1
                                                green: 0
                                                red: 0
                                            3:
                                              id: '15'
                                              type: ActiveHinge
                                              orientation: 0
                                              params:
                                                blue: 0.58
                                                green: 0.08
                                                red: 1
                            2:
                              id: 7s2
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
                            3:
                              id: 7s3
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
                2:
                  id: 4s2
                  type: TouchSensor
                  orientation: 0
                  params:
                    blue: 0.7
                    green: 0.7
                    red: 0.7
                3:
                  id: 4s3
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
      layer: output
      part_id: '3'
      type: Oscillator
    node3:
      id: node3
      layer: input
      part_id: 4s3
      type: Input
    node4:
      id: node4
      layer: input
      part_id: 4s2
      type: Input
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
      layer: input
      part_id: 7s3
      type: Input
    node8:
      id: node8
      layer: input
      part_id: 7s2
      type: Input
    node9:
      id: node9
      layer: output
      part_id: '8'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '9'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '10'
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
    src: node3
    weight: -1
  - dst: node2
    src: node3
    weight: 0.34202677677542814
  - dst: node1
    src: node1
    weight: 0.7384263228610002
  - dst: node1
    src: node4
    weight: 0.9459264286992299
  - dst: node5
    src: node4
    weight: -0.1311174210022319
  - dst: node6
    src: node3
    weight: -0.1311174210022319
  - dst: node1
    src: node7
    weight: 0.34202677677542814
  - dst: node5
    src: node7
    weight: -0.9255625889216572
  - dst: node1
    src: node8
    weight: -0.26930373160097965
  - dst: node9
    src: node8
    weight: -0.1311174210022319
  - dst: node10
    src: node3
    weight: 0.5784107531754663
  - dst: node11
    src: node3
    weight: -0.1311174210022319
  - dst: node12
    src: node3
    weight: -0.1311174210022319
  - dst: node13
    src: node3
    weight: 0.5784107531754663
  - dst: node14
    src: node4
    weight: 0.8322816486289581
  params:
    node1:
      amplitude: 4.423710154030076
      period: 9.596225739553478
      phase_offset: 7.237979139050495
    node2:
      amplitude: 8.548371634350133
      period: 6.159626535350179
      phase_offset: 1
    node5:
      amplitude: 1.2713977237110201
      period: 5.516197339968202
      phase_offset: 9.715343687639859
    node6:
      amplitude: 1.2713977237110201
      period: 5.516197339968202
      phase_offset: 9.715343687639859
    node9:
      amplitude: 1.2713977237110201
      period: 5.516197339968202
      phase_offset: 9.715343687639859
    node10:
      amplitude: 8.467127211461271
      period: 1.8174881167349768
      phase_offset: 5.271403704590934
    node11:
      amplitude: 1.2713977237110201
      period: 5.516197339968202
      phase_offset: 9.715343687639859
    node12:
      amplitude: 1.2713977237110201
      period: 5.516197339968202
      phase_offset: 9.715343687639859
    node13:
      amplitude: 8.467127211461271
      period: 1.8174881167349768
      phase_offset: 5.271403704590934
    node14:
      amplitude: 4.131076472741619
      period: 9.533961149058324
      phase_offset: 2.975610080302074
