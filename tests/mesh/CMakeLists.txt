# Tests of stage 'mesh'.
