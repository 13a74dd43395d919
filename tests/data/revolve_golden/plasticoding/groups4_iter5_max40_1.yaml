id: robot_1036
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
            2:
              id: '4'
              type: FixedBrick
              orientation: 0
              params:
                blue: 1
                green: 0
                red: 0
              children:
                3:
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
                                                  children:
                                                    1:
                                                      id: '15'
                                                      type: ActiveHinge
                                                      orientation: 270
                                                      params:
                                                        blue: 0.58
                                                        green: 0.08
                                                        red: 1
                                                      children:
                                                        1:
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
                                                                      orientation: 0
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
                                                                          children:
                                                                            1:
                                                                              id: '21'
                                                                              type: ActiveHinge
                                                                              orientation: 0
                                                                              params:
                                                                                blue: 0.58
                                                                                green: 0.08
                                                                                red: 1
                                                                              children:
                                                                                1:
                                                                                  id: '22'
                                                                                  type: ActiveHinge
                                                                                  orientation: 0
                                                                                  params:
                                                                                    blue: 0.58
                                                                                    green: 0.08
                                                                                    red: 1
                                                                                  children:
                                                                                    1:
                                                                                      id: '23'
                                                                                      type: ActiveHinge
                                                                                      orientation: 0
                                                                                      params:
                                                                                        blue: 0.58
                                                                                        green: 0.08
                                                                                        red: 1
                                                                                      children:
                                                                                        1:
                                                                                          id: '24'
                                                                                          type: ActiveHinge
                                                                                          orientation: 0
                                                                                          params:
                                                                                            blue: 0.58
                                                                                            green: 0.08
                                                                                            red: 1
                                                                                          children:
                                                                                            1:
                                                                                              id: '25'
                                                                                              type: FixedBrick
                                                                                              orientation: 0
                                                                                              params:
                                                                                                blue: 1
                                                                                                green: 0
                                                                                                red: 0
                                                                                              children:
                                                                                                1:
                                                                                                  id: '26'
                                                                                                  type: ActiveHinge
                                                                                                  orientation: 0
                                                                                                  params:
                                                                                                    blue: 0.58
                                                                                                    green: 0.08
                                                                                                    red: 1
                                                                                                  children:
                                                                                                    1:
                                                                                                      id: '27'
                                                                                                      type: ActiveHinge
                                                                                                      orientation: 0
                                                                                                      params:
                                                                                                        blue: 0.58
                                                                                                        green: 0.08
                                                                                                        red: 1
                                                                                                      children:
                                                                                                        1:
                                                                                                          id: '28'
                                                                                                          type: ActiveHinge
                                                                                                          orientation: 0
                                                                                                          params:
                                                                                                            blue: 0.58
                                                                                                            green: 0.08
                                                                                                            red: 1
                                                                                                          children:
                                                                                                            1:
                                                                                                              id: '29'
                                                                                                              type: FixedBrick
                                                                                                              orientation: 0
                                                                                                              params:
                                                                                                                blue: 1
                                                                                                                green: 0
                                                                                                                red: 0
                                                                                                              children:
                                                                                                                2:
                                                                                                                  id: 29s2
                                                                                                                  type: TouchSensor
                                                                                                                  orientation: 0
                                                                                                                  params:
                                                                                                                    blue: 0.7
                                                                                                                    green: 0.7
                                                                                                                    red: 0.7
                                                                                                                3:
                                                                                                                  id: '30'
                                                                                                                  type: FixedBrick
                                                                                                                  orientation: 0
                                                                                                                  params:
                                                                                                                    blue: 1
                                                                                                                    green: 0
                                                                                                                    red: 0
                                                                                                                  children:
                                                                                                                    1:
                                                                                                                      id: '31'
                                                                                                                      type: ActiveHinge
                                                                                                                      orientation: 0
                                                                                                                      params:
                                                                                                                        blue: 0.58
                                                                                                                        green: 0.08
                                                                                                                        red: 1
                                                                                                                      children:
                                                                                                                        1:
                                                                                                                          id: '32'
                                                                                                                          type: ActiveHinge
                                                                                                                          orientation: 0
                                                                                                                          params:
                                                                                                                            blue: 0.58
                                                                                                                            green: 0.08
                                                                                                                            red: 1
                                                                                                                          children:
                                                                                                                            1:
                                                                                                                              id: '33'
                                                                                                                              type: ActiveHinge
                                                                                                                              orientation: 0
                                                                                                                              params:
                                                                                                                                blue: 0.58
                                                                                                                                green: 0.08
                                                                                                                                red: 1
                                                                                                                              children:
                                                                                                                                1:
                                                                                                                                  id: '34'
                                                                                                                                  type: FixedBrick
                                                                                                                                  orientation: 0
                                                                                                                                  params:
                                                                                                                                    blue: 1
                                                                                                                                    green: 0
                                                                                                                                    red: 0
                                                                                                                                  children:
                                                                                                                                    2:
                                                                                                                                      id: 34s2
                                                                                                                                      type: TouchSensor
                                                                                                                                      orientation: 0
                                                                                                                                      params:
                                                                                                                                        blue: 0.7
                                                                                                                                        green: 0.7
                                                                                                                                        red: 0.7
                                                                                                                                    3:
                                                                                                                                      id: '35'
                                                                                                                                      type: FixedBrick
                                                                                                                                      orientation: 0
                                                                                                                                      params:
                                                                                                                                        blue: 1
                                                                                                                                        green: 0
                                                                                                                                        red: 0
                                                                                                                                      children:
                                                                                                                                        1:
                                                                                                                                          id: '36'
                                                                                                                                          type: ActiveHinge
                                                                                                                                          orientation: 0
                                                                                                                                          params:
                                                                                                                                            blue: 0.58
                                                                                                                                            green: 0.08
                                                                                                                                            red: 1
                                                                                                                                          children:
                                                                                                                                            1:
                                                                                                                                              id: '37'
                                                                                                                                              type: ActiveHinge
                                                                                                                                              orientation: 0
                                                                                                                                              params:
                                                                                                                                                blue: 0.58
                                                                                                                                                green: 0.08
                                                                                                                                                red: 1
                                                                                                                                              children:
                                                                                                                                                1:
                                                                                                                                                  id: '38'
                                                                                                                                                  type: ActiveHinge
                                                                                                                                                  orientation: 0
                                                                                                                                                  params:
                                                                                                                                                    blue: 0.58
                                                                                                                                                    green: 0.08
                                                                                                                                                    red: 1
                                                                                                                                                  children:
                                                                                                                                                    1:
                                                                                                                                                      id: '39'
                                                                                                                                                      type: FixedBrick
                                                                                                                                                      orientation: 0
                                                                                                                                                      params:
                                                                                                                                                        blue: 1
                                                                                                                                                        green: 0
                                                                                                                                                        red: 0
                                                                                                                                                      children:
                                                                                                                                                        3:
                                                                                                                                                          id: '40'
                                                                                                                                                          type: ActiveHinge
                                                                                                                                                          orientation: 0
                                                                                                                                                          params:
                                                                                                                                                            blue: 0.58
                                                                                                                                                            green: 0.08
                                                                                                                                                            red: 1
                                    2:
                                      id: 9s2
                                      type: TouchSensor
                                      orientation: 0
                                      params:
                                        blue: 0.7
                                        green: 0.7
                                        red: 0.7
                                    3:
                                      id: '10'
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
      part_id: '5'
      type: Oscillator
    node3:
      id: node3
      layer: output
      part_id: '6'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '7'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '8'
      type: Oscillator
    node6:
      id: node6
      layer: input
      part_id: 9s2
      type: Input
    node7:
      id: node7
      layer: output
      part_id: '11'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '13'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '14'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '15'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '17'
      type: Oscillator
    node12:
      id: node12
      layer: output
      part_id: '18'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '19'
      type: Oscillator
    node14:
      id: node14
      layer: output
      part_id: '20'
      type: Oscillator
    node15:
      id: node15
      layer: output
      part_id: '21'
      type: Oscillator
    node16:
      id: node16
      layer: output
      part_id: '22'
      type: Oscillator
    node17:
      id: node17
      layer: output
      part_id: '23'
      type: Oscillator
    node18:
      id: node18
      layer: output
      part_id: '24'
      type: Oscillator
    node19:
      id: node19
      layer: output
      part_id: '26'
      type: Oscillator
    node20:
      id: node20
      layer: output
      part_id: '27'
      type: Oscillator
    node21:
      id: node21
      layer: output
      part_id: '28'
      type: Oscillator
    node22:
      id: node22
      layer: input
      part_id: 29s2
      type: Input
    node23:
      id: node23
      layer: output
      part_id: '31'
      type: Oscillator
    node24:
      id: node24
      layer: output
      part_id: '32'
      type: Oscillator
    node25:
      id: node25
      layer: output
      part_id: '33'
      type: Oscillator
    node26:
      id: node26
      layer: input
      part_id: 34s2
      type: Input
    node27:
      id: node27
      layer: output
      part_id: '36'
      type: Oscillator
    node28:
      id: node28
      layer: output
      part_id: '37'
      type: Oscillator
    node29:
      id: node29
      layer: output
      part_id: '38'
      type: Oscillator
    node30:
      id: node30
      layer: output
      part_id: '40'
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
    src: node6
    weight: -1
  - dst: node2
    src: node6
    weight: -1
  - dst: node3
    src: node6
    weight: -0.8769680963066016
  - dst: node4
    src: node6
    weight: -0.4610197084748533
  - dst: node5
    src: node6
    weight: 0.7476583468191214
  - dst: node1
    src: node1
    weight: -0.8634487559620208
  - dst: node7
    src: node6
    weight: -0.8769680963066016
  - dst: node8
    src: node6
    weight: -0.9403045905440406
  - dst: node9
    src: node6
    weight: -0.8769680963066016
  - dst: node10
    src: node6
    weight: -0.48291947674328806
  - dst: node11
    src: node6
    weight: -0.5524666465367829
  - dst: node12
    src: node6
    weight: 0.49260468026633153
  - dst: node13
    src: node6
    weight: -0.48103174377713853
  - dst: node13
    src: node13
    weight: -0.7624388172220264
  - dst: node14
    src: node6
    weight: -0.4610197084748533
  - dst: node14
    src: node14
    weight: -0.7624388172220264
  - dst: node15
    src: node6
    weight: -0.48291947674328806
  - dst: node16
    src: node6
    weight: -0.5524666465367829
  - dst: node17
    src: node6
    weight: 0.49260468026633153
  - dst: node18
    src: node6
    weight: -0.48103174377713853
  - dst: node19
    src: node6
    weight: -0.5524666465367829
  - dst: node20
    src: node6
    weight: 0.49260468026633153
  - dst: node21
    src: node6
    weight: -0.6860285026939787
  - dst: node1
    src: node22
    weight: -1
  - dst: node23
    src: node6
    weight: -0.5524666465367829
  - dst: node24
    src: node6
    weight: 0.49260468026633153
  - dst: node25
    src: node6
    weight: -0.48103174377713853
  - dst: node1
    src: node26
    weight: 0.7476583468191214
  - dst: node27
    src: node6
    weight: -0.5524666465367829
  - dst: node28
    src: node6
    weight: 0.49260468026633153
  - dst: node29
    src: node6
    weight: -0.48103174377713853
  - dst: node30
    src: node6
    weight: -0.15483295733169422
  - dst: node30
    src: node30
    weight: -0.4760192790325548
  params:
    node1:
      amplitude: 10
      period: 10
      phase_offset: 10
    node2:
      amplitude: 7.37668656783629
      period: 10
      phase_offset: 1
    node3:
      amplitude: 3.0320277709248185
      period: 2.6328881832583786
      phase_offset: 8.024539189281903
    node4:
      amplitude: 5.208027491963744
      period: 1.096013212012991
      phase_offset: 9.993830973282389
    node5:
      amplitude: 7.637667770663223
      period: 4.481094774943247
      phase_offset: 2.399080813879282
    node7:
      amplitude: 3.809540804796132
      period: 2.6328881832583786
      phase_offset: 8.864263470228586
    node8:
      amplitude: 7.37668656783629
      period: 6.909224713768493
      phase_offset: 5.421943425860533
    node9:
      amplitude: 3.809540804796132
      period: 2.6328881832583786
      phase_offset: 8.864263470228586
    node10:
      amplitude: 7.637667770663223
      period: 3.9033289939159896
      phase_offset: 2.399080813879282
    node11:
      amplitude: 1.0111959178323207
      period: 7.329691963481238
      phase_offset: 2.16385920040062
    node12:
      amplitude: 1.3764430457051393
      period: 7.636045881320961
      phase_offset: 4.817701544867086
    node13:
      amplitude: 8.096405246585803
      period: 1.3516971164428968
      phase_offset: 3.5334698431161558
    node14:
      amplitude: 3.816040754745849
      period: 1.096013212012991
      phase_offset: 9.993830973282389
    node15:
      amplitude: 7.637667770663223
      period: 3.9033289939159896
      phase_offset: 2.399080813879282
    node16:
      amplitude: 1.0111959178323207
      period: 7.329691963481238
      phase_offset: 2.16385920040062
    node17:
      amplitude: 1.3764430457051393
      period: 7.636045881320961
      phase_offset: 4.817701544867086
    node18:
      amplitude: 8.096405246585803
      period: 1.3516971164428968
      phase_offset: 3.5334698431161558
    node19:
      amplitude: 1.0111959178323207
      period: 7.329691963481238
      phase_offset: 2.16385920040062
    node20:
      amplitude: 1.3764430457051393
      period: 7.636045881320961
      phase_offset: 4.817701544867086
    node21:
      amplitude: 8.096405246585803
      period: 1.3516971164428968
      phase_offset: 3.5334698431161558
    node23:
      amplitude: 1.0111959178323207
      period: 7.329691963481238
      phase_offset: 2.16385920040062
    node24:
      amplitude: 1.3764430457051393
      period: 7.636045881320961
      phase_offset: 4.817701544867086
    node25:
      amplitude: 8.096405246585803
      period: 1.3516971164428968
      phase_offset: 3.5334698431161558
    node27:
      amplitude: 1.0111959178323207
      period: 7.329691963481238
      phase_offset: 2.16385920040062
    node28:
      amplitude: 1.3764430457051393
      period: 7.636045881320961
      phase_offset: 4.817701544867086
    node29:
      amplitude: 9.66884452854288
      period: 1.3516971164428968
      phase_offset: 3.5334698431161558
    node30:
      amplitude: 5.91618154679615
      period: 4.189809165328862
      phase_offset: 4.73182910282536
