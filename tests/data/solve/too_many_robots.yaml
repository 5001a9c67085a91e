# 201 robots: one more than fleet solve promises a schedule for within a time limit (schedulers/sizes.py)
name: too-many-robots
robots:
- id: r0
  capabilities: [scan]
- id: r1
  capabilities: [scan]
- id: r2
  capabilities: [scan]
- id: r3
  capabilities: [scan]
- id: r4
  capabilities: [scan]
- id: r5
  capabilities: [scan]
- id: r6
  capabilities: [scan]
- id: r7
  capabilities: [scan]
- id: r8
  capabilities: [scan]
- id: r9
  capabilities: [scan]
- id: r10
  capabilities: [scan]
- id: r11
  capabilities: [scan]
- id: r12
  capabilities: [scan]
- id: r13
  capabilities: [scan]
- id: r14
  capabilities: [scan]
- id: r15
  capabilities: [scan]
- id: r16
  capabilities: [scan]
- id: r17
  capabilities: [scan]
- id: r18
  capabilities: [scan]
- id: r19
  capabilities: [scan]
- id: r20
  capabilities: [scan]
- id: r21
  capabilities: [scan]
- id: r22
  capabilities: [scan]
- id: r23
  capabilities: [scan]
- id: r24
  capabilities: [scan]
- id: r25
  capabilities: [scan]
- id: r26
  capabilities: [scan]
- id: r27
  capabilities: [scan]
- id: r28
  capabilities: [scan]
- id: r29
  capabilities: [scan]
- id: r30
  capabilities: [scan]
- id: r31
  capabilities: [scan]
- id: r32
  capabilities: [scan]
- id: r33
  capabilities: [scan]
- id: r34
  capabilities: [scan]
- id: r35
  capabilities: [scan]
- id: r36
  capabilities: [scan]
- id: r37
  capabilities: [scan]
- id: r38
  capabilities: [scan]
- id: r39
  capabilities: [scan]
- id: r40
  capabilities: [scan]
- id: r41
  capabilities: [scan]
- id: r42
  capabilities: [scan]
- id: r43
  capabilities: [scan]
- id: r44
  capabilities: [scan]
- id: r45
  capabilities: [scan]
- id: r46
  capabilities: [scan]
- id: r47
  capabilities: [scan]
- id: r48
  capabilities: [scan]
- id: r49
  capabilities: [scan]
- id: r50
  capabilities: [scan]
- id: r51
  capabilities: [scan]
- id: r52
  capabilities: [scan]
- id: r53
  capabilities: [scan]
- id: r54
  capabilities: [scan]
- id: r55
  capabilities: [scan]
- id: r56
  capabilities: [scan]
- id: r57
  capabilities: [scan]
- id: r58
  capabilities: [scan]
- id: r59
  capabilities: [scan]
- id: r60
  capabilities: [scan]
- id: r61
  capabilities: [scan]
- id: r62
  capabilities: [scan]
- id: r63
  capabilities: [scan]
- id: r64
  capabilities: [scan]
- id: r65
  capabilities: [scan]
- id: r66
  capabilities: [scan]
- id: r67
  capabilities: [scan]
- id: r68
  capabilities: [scan]
- id: r69
  capabilities: [scan]
- id: r70
  capabilities: [scan]
- id: r71
  capabilities: [scan]
- id: r72
  capabilities: [scan]
- id: r73
  capabilities: [scan]
- id: r74
  capabilities: [scan]
- id: r75
  capabilities: [scan]
- id: r76
  capabilities: [scan]
- id: r77
  capabilities: [scan]
- id: r78
  capabilities: [scan]
- id: r79
  capabilities: [scan]
- id: r80
  capabilities: [scan]
- id: r81
  capabilities: [scan]
- id: r82
  capabilities: [scan]
- id: r83
  capabilities: [scan]
- id: r84
  capabilities: [scan]
- id: r85
  capabilities: [scan]
- id: r86
  capabilities: [scan]
- id: r87
  capabilities: [scan]
- id: r88
  capabilities: [scan]
- id: r89
  capabilities: [scan]
- id: r90
  capabilities: [scan]
- id: r91
  capabilities: [scan]
- id: r92
  capabilities: [scan]
- id: r93
  capabilities: [scan]
- id: r94
  capabilities: [scan]
- id: r95
  capabilities: [scan]
- id: r96
  capabilities: [scan]
- id: r97
  capabilities: [scan]
- id: r98
  capabilities: [scan]
- id: r99
  capabilities: [scan]
- id: r100
  capabilities: [scan]
- id: r101
  capabilities: [scan]
- id: r102
  capabilities: [scan]
- id: r103
  capabilities: [scan]
- id: r104
  capabilities: [scan]
- id: r105
  capabilities: [scan]
- id: r106
  capabilities: [scan]
- id: r107
  capabilities: [scan]
- id: r108
  capabilities: [scan]
- id: r109
  capabilities: [scan]
- id: r110
  capabilities: [scan]
- id: r111
  capabilities: [scan]
- id: r112
  capabilities: [scan]
- id: r113
  capabilities: [scan]
- id: r114
  capabilities: [scan]
- id: r115
  capabilities: [scan]
- id: r116
  capabilities: [scan]
- id: r117
  capabilities: [scan]
- id: r118
  capabilities: [scan]
- id: r119
  capabilities: [scan]
- id: r120
  capabilities: [scan]
- id: r121
  capabilities: [scan]
- id: r122
  capabilities: [scan]
- id: r123
  capabilities: [scan]
- id: r124
  capabilities: [scan]
- id: r125
  capabilities: [scan]
- id: r126
  capabilities: [scan]
- id: r127
  capabilities: [scan]
- id: r128
  capabilities: [scan]
- id: r129
  capabilities: [scan]
- id: r130
  capabilities: [scan]
- id: r131
  capabilities: [scan]
- id: r132
  capabilities: [scan]
- id: r133
  capabilities: [scan]
- id: r134
  capabilities: [scan]
- id: r135
  capabilities: [scan]
- id: r136
  capabilities: [scan]
- id: r137
  capabilities: [scan]
- id: r138
  capabilities: [scan]
- id: r139
  capabilities: [scan]
- id: r140
  capabilities: [scan]
- id: r141
  capabilities: [scan]
- id: r142
  capabilities: [scan]
- id: r143
  capabilities: [scan]
- id: r144
  capabilities: [scan]
- id: r145
  capabilities: [scan]
- id: r146
  capabilities: [scan]
- id: r147
  capabilities: [scan]
- id: r148
  capabilities: [scan]
- id: r149
  capabilities: [scan]
- id: r150
  capabilities: [scan]
- id: r151
  capabilities: [scan]
- id: r152
  capabilities: [scan]
- id: r153
  capabilities: [scan]
- id: r154
  capabilities: [scan]
- id: r155
  capabilities: [scan]
- id: r156
  capabilities: [scan]
- id: r157
  capabilities: [scan]
- id: r158
  capabilities: [scan]
- id: r159
  capabilities: [scan]
- id: r160
  capabilities: [scan]
- id: r161
  capabilities: [scan]
- id: r162
  capabilities: [scan]
- id: r163
  capabilities: [scan]
- id: r164
  capabilities: [scan]
- id: r165
  capabilities: [scan]
- id: r166
  capabilities: [scan]
- id: r167
  capabilities: [scan]
- id: r168
  capabilities: [scan]
- id: r169
  capabilities: [scan]
- id: r170
  capabilities: [scan]
- id: r171
  capabilities: [scan]
- id: r172
  capabilities: [scan]
- id: r173
  capabilities: [scan]
- id: r174
  capabilities: [scan]
- id: r175
  capabilities: [scan]
- id: r176
  capabilities: [scan]
- id: r177
  capabilities: [scan]
- id: r178
  capabilities: [scan]
- id: r179
  capabilities: [scan]
- id: r180
  capabilities: [scan]
- id: r181
  capabilities: [scan]
- id: r182
  capabilities: [scan]
- id: r183
  capabilities: [scan]
- id: r184
  capabilities: [scan]
- id: r185
  capabilities: [scan]
- id: r186
  capabilities: [scan]
- id: r187
  capabilities: [scan]
- id: r188
  capabilities: [scan]
- id: r189
  capabilities: [scan]
- id: r190
  capabilities: [scan]
- id: r191
  capabilities: [scan]
- id: r192
  capabilities: [scan]
- id: r193
  capabilities: [scan]
- id: r194
  capabilities: [scan]
- id: r195
  capabilities: [scan]
- id: r196
  capabilities: [scan]
- id: r197
  capabilities: [scan]
- id: r198
  capabilities: [scan]
- id: r199
  capabilities: [scan]
- id: r200
  capabilities: [scan]
tasks:
- id: t0
  duration: 5
  requires: [scan]
