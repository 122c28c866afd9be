# Tests of stage 'render'.
