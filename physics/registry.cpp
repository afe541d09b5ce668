// The one explicit list of physics modules (filled in as modules land).
