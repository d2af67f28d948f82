<?xml version="1.0"?>
<!-- Hostile input: XML whose top element is not <robot> -->
<sdf version="1.6"><model name="m"/></sdf>
