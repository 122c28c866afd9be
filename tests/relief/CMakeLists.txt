# Tests of stage 'relief'.
