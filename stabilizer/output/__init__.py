"""Presentation of finished results: plots (:mod:`.plotting`), text for the command line
(:mod:`.text`), reports (:mod:`.report`) and progress on stderr (:mod:`.progress`)."""
