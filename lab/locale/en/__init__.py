"""English (``--lang en``): the same keys and fields as ``lab/locale/ko``; see lab.locale."""
