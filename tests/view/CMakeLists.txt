# Tests of stage 'view'.
