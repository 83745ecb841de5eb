log labview/bad/wrong-separator.lvm
