# Tests of stage 'export'.
