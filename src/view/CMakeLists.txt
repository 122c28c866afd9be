# Stage 'view': filled in by its implementation.
