# Stage 'batch': manifests of independent relievo jobs and their runners (GNU parallel, Slurm arrays).
relievo_add_library(batch
  SOURCES manifest.cpp batch.cpp contact_sheet.cpp
  DEPENDS relievo_core glm::glm nlohmann_json::nlohmann_json)
