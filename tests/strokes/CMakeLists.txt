# Tests of stage 'strokes'.
