// Build placeholder until this folder has sources; delete when it does.
