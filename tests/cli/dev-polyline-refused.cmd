survey real/resinsight-wellpath-a.dev
