log labview/bad/channel-count.lvm
