// Placeholder: figures (issue 3) go here.
