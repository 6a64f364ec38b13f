loss: huber
foo: 1
