# Stage 'strokes': filled in by its implementation.
