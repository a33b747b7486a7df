# crush-post sources land here (see issue on post-processing).
