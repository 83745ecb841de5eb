log labview/public/with_empty_fields.lvm
