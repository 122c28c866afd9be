# Tests of stage 'compose'.
