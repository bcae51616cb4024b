// Placeholder: the time-optimal method (issue 4) goes here.
