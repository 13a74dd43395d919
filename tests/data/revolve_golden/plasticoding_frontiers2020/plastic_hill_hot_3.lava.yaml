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
    1:
      id: '2'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
    2:
      id: '3'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
      children:
        1:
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
                      orientation: 0
                      params:
                        blue: 0.58
                        green: 0.08
                        red: 1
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
                                  type: ActiveHinge
                                  orientation: 270
                                  params:
                                    blue: 0.58
                                    green: 0.08
                                    red: 1
                                  children:
                                    1:
                                      id: '12'
                                      type: ActiveHinge
                                      orientation: 90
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
                                              orientation: 270
                                              params:
                                                blue: 0.58
                                                green: 0.08
                                                red: 1
                                              children:
                                                1:
                                                  id: '15'
                                                  type: ActiveHinge
                                                  orientation: 0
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
                                                          id: 16s1
                                                          type: TouchSensor
                                                          orientation: 0
                                                          params:
                                                            blue: 0.7
                                                            green: 0.7
                                                            red: 0.7
                                                        2:
                                                          id: '17'
                                                          type: FixedBrick
                                                          orientation: 0
                                                          params:
                                                            blue: 1
                                                            green: 0
                                                            red: 0
                                                          children:
                                                            2:
                                                              id: '19'
                                                              type: FixedBrick
                                                              orientation: 0
                                                              params:
                                                                blue: 1
                                                                green: 0
                                                                red: 0
                                                            3:
                                                              id: 17s3
                                                              type: TouchSensor
                                                              orientation: 0
                                                              params:
                                                                blue: 0.7
                                                                green: 0.7
                                                                red: 0.7
                                                        3:
                                                          id: '18'
                                                          type: ActiveHinge
                                                          orientation: 90
                                                          params:
                                                            blue: 0
                                                            green: 0
                                                            red: 0.7
                                                          children:
                                                            1:
                                                              id: '20'
                                                              type: FixedBrick
                                                              orientation: 270
                                                              params:
                                                                blue: 1
                                                                green: 0
                                                                red: 0
    3:
      id: '4'
      type: ActiveHinge
      orientation: 90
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
      part_id: '3'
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
      layer: input
      part_id: 16s1
      type: Input
    node15:
      id: node15
      layer: input
      part_id: 17s3
      type: Input
    node16:
      id: node16
      layer: output
      part_id: '18'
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
    src: node14
    weight: -1
  - dst: node2
    src: node14
    weight: 0.48364431788407214
  - dst: node3
    src: node14
    weight: 0.5845602564022074
  - dst: node4
    src: node14
    weight: 0.9099906685989838
  - dst: node5
    src: node14
    weight: 0.8961394886471026
  - dst: node6
    src: node14
    weight: -0.09343155659491376
  - dst: node7
    src: node14
    weight: 0.3862841589399748
  - dst: node8
    src: node14
    weight: 0.8900269335216338
  - dst: node9
    src: node14
    weight: 0.20347855878372
  - dst: node10
    src: node14
    weight: -0.5211286419820482
  - dst: node11
    src: node14
    weight: -0.6273062813328287
  - dst: node12
    src: node14
    weight: -0.26170159639886204
  - dst: node13
    src: node14
    weight: 0.8618659015588228
  - dst: node2
    src: node15
    weight: 1
  - dst: node16
    src: node15
    weight: 0.4462763071579799
  - dst: node16
    src: node16
    weight: 0.033545498848890354
  - dst: node1
    src: node1
    weight: 0.16621407367348673
  - dst: node2
    src: node2
    weight: -0.8017717838331568
  - dst: node1
    src: node15
    weight: 1
  - dst: node16
    src: node14
    weight: 0.9478132741834804
  params:
    node1:
      amplitude: 10
      period: 1
      phase_offset: 1
    node2:
      amplitude: 10
      period: 10
      phase_offset: 1
    node3:
      amplitude: 2.110252692038377
      period: 1
      phase_offset: 7.0207672111273265
    node4:
      amplitude: 7.210446915125018
      period: 2.81912827642776
      phase_offset: 5.824033868316997
    node5:
      amplitude: 4.801286685492777
      period: 3.961735165346763
      phase_offset: 2.1111558986814227
    node6:
      amplitude: 6.8910433099102875
      period: 1.4631493896902388
      phase_offset: 6.099982570969926
    node7:
      amplitude: 3.554500153940122
      period: 7.086912256682304
      phase_offset: 1.6145546786250098
    node8:
      amplitude: 3.3318734432467716
      period: 1
      phase_offset: 7.967649137185532
    node9:
      amplitude: 4.396320592159331
      period: 1.141338344164669
      phase_offset: 3.5740087249403185
    node10:
      amplitude: 6.776247961262122
      period: 2.142978367197296
      phase_offset: 2.4277287613610996
    node11:
      amplitude: 7.782923143078664
      period: 4.232740658266965
      phase_offset: 3.7490514565063617
    node12:
      amplitude: 5.352033569687282
      period: 7.558481961673901
      phase_offset: 1.507243757142207
    node13:
      amplitude: 2.121173155820143
      period: 9.950514799969588
      phase_offset: 6.025185260891239
    node16:
      amplitude: 1.803228922738749
      period: 7.981752896345101
      phase_offset: 1.6827632530947383
