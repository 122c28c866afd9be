# Stage 'canvas': filled in by its implementation.
