# Tests of stage 'canvas'.
