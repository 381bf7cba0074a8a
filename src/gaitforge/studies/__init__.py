"""Studies: experiments over many runs, each a page regenerated from committed small files."""
