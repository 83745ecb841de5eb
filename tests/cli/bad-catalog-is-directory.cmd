catalog bad/
