id: robot_1029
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
              orientation: 0
              params:
                blue: 0
                green: 0
                red: 0.7
              children:
                1:
                  id: '6'
                  type: ActiveHinge
                  orientation: 270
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
                          orientation: 270
                          params:
                            blue: 0.58
                            green: 0.08
                            red: 1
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
          id: '9'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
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
            3:
              id: 9s3
              type: TouchSensor
              orientation: 0
              params:
                blue: 0.7
                green: 0.7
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
      layer: output
      part_id: '2'
      type: Oscillator
    node2:
      id: node2
      layer: input
      part_id: 1s3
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
      layer: input
      part_id: 9s3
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
    weight: 1.854234799485437
  - dst: node3
    src: node2
    weight: 0.3
  - dst: node4
    src: node2
    weight: 0.9913009555384855
  - dst: node5
    src: node2
    weight: 1.9583754237474182
  - dst: node5
    src: node5
    weight: 0.5601363581537395
  - dst: node6
    src: node2
    weight: -0.24449880796113999
  - dst: node1
    src: node1
    weight: 0.5601363581537395
  - dst: node7
    src: node2
    weight: 1.9583754237474182
  - dst: node7
    src: node7
    weight: 0.5601363581537395
  - dst: node8
    src: node2
    weight: -0.24449880796113999
  - dst: node9
    src: node2
    weight: -0.09715797775361396
  - dst: node10
    src: node2
    weight: -0.19831638009347657
  - dst: node11
    src: node2
    weight: 0.4845780190444189
  - dst: node1
    src: node12
    weight: 0.4992329744508538
  params:
    node1:
      amplitude: 8.932468190127985
      period: 10
      phase_offset: 3.4783725054189
    node3:
      amplitude: 2.5036277758752927
      period: 3.5766014341155565
      phase_offset: 10
    node4:
      amplitude: 8.503798991778368
      period: 7.334423520313708
      phase_offset: 8.952483040862695
    node5:
      amplitude: 8.865867406007226
      period: 2.662556939305322
      phase_offset: 6.194633949999859
    node6:
      amplitude: 3.949518775224912
      period: 6.009632401966158
      phase_offset: 4.549711896626299
    node7:
      amplitude: 8.865867406007226
      period: 2.662556939305322
      phase_offset: 6.194633949999859
    node8:
      amplitude: 3.949518775224912
      period: 5.439318604366618
      phase_offset: 4.549711896626299
    node9:
      amplitude: 9.618234360884008
      period: 8.66075751343568
      phase_offset: 6.461429080095018
    node10:
      amplitude: 3.7793362441241474
      period: 6.030214323813356
      phase_offset: 5.7047163935422045
    node11:
      amplitude: 6.824806587857313
      period: 4.03984565318855
      phase_offset: 9.534148611191254
