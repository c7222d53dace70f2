# Wire format (issue 2): to be filled.
