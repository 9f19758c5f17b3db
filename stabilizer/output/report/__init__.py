"""Design reports, the paper's figures and study summaries as HTML, PDF and JSON, rendered from
finished results only (:mod:`.render`, :mod:`.study`)."""
