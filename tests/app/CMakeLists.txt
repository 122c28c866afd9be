# Tests of stage 'app'.
